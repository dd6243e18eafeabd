#include "core/fem/modal_analysis.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/mesh/box_tet_mesh.h"
#include "core/fem/mass_orthogonal_basis.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;

FemModel SmallBox() {
  Material material;
  material.youngs_modulus = 2e5;
  material.poisson_ratio = 0.3;
  return BuildFemModel(MakeBoxTetMesh({3, 2, 2}, {0.9, 0.5, 0.35}), material).value();
}

TEST(ComputeLinearModes, MatchesDenseGeneralizedEigensolver) {
  const FemModel model = SmallBox();
  ModalAnalysisOptions options;
  options.num_modes = 10;
  const LinearModes modes = ComputeLinearModes(model, options).value();

  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(
      Eigen::MatrixXd(model.stiffness), Eigen::MatrixXd(model.mass));
  const Eigen::VectorXd reference = dense.eigenvalues().segment(6, options.num_modes);
  // The comparison of subspaces below needs the cut after mode r to fall in a spectral gap.
  ASSERT_GT(dense.eigenvalues()(6 + options.num_modes) - reference(options.num_modes - 1),
            1e-6 * reference(options.num_modes - 1));
  EXPECT_LT((modes.eigenvalues - reference).norm(), 1e-8 * reference.norm());
  const Eigen::MatrixXd reference_modes = dense.eigenvectors().middleCols(6, options.num_modes);
  const Eigen::MatrixXd overlap = modes.modes.transpose() * model.mass * reference_modes;
  EXPECT_LT((modes.modes * overlap - reference_modes).norm(), 1e-6 * reference_modes.norm());
  for (int i = 0; i < options.num_modes; ++i)
    EXPECT_NEAR(modes.frequencies_hz(i), std::sqrt(reference(i)) / (2 * kPi), 1e-8 * modes.frequencies_hz(i));
}

TEST(ComputeLinearModes, FreeBodyHasSixRigidModesAndMassOrthonormalElasticModes) {
  const FemModel model = SmallBox();
  ModalAnalysisOptions options;
  options.num_modes = 12;
  const LinearModes modes = ComputeLinearModes(model, options).value();
  EXPECT_EQ(modes.num_rigid_modes, 6);
  EXPECT_LT(modes.shift, 0);
  ASSERT_EQ(modes.modes.cols(), 12);
  EXPECT_LT((modes.modes.transpose() * model.mass * modes.modes - Eigen::MatrixXd::Identity(12, 12)).norm(),
            1e-12);
  EXPECT_LT((RigidModes(model).transpose() * model.mass * modes.modes).norm(), 1e-12);
  for (int i = 0; i < 12; ++i) {
    const Eigen::VectorXd phi = modes.modes.col(i);
    const Eigen::VectorXd k_phi = model.stiffness * phi;
    EXPECT_LT((k_phi - modes.eigenvalues(i) * (model.mass * phi)).norm(), 1e-7 * k_phi.norm()) << i;
    if (i > 0) {
      EXPECT_GE(modes.eigenvalues(i), modes.eigenvalues(i - 1));
    }
  }
  EXPECT_GT(modes.eigenvalues(0), 0);
}

TEST(ComputeLinearModes, TwoDisconnectedBodiesAreRejected) {
  const TetMesh a = MakeBoxTetMesh({2, 1, 1}, {1, 0.5, 0.5});
  const TetMesh b = MakeBoxTetMesh({2, 1, 1}, {1, 0.5, 0.5}, {0, 2, 0});
  TetMesh both;
  both.rest.resize(3, a.num_vertices() + b.num_vertices());
  both.rest << a.rest, b.rest;
  both.tets.resize(4, a.num_tets() + b.num_tets());
  both.tets << a.tets, (b.tets.array() + a.num_vertices()).matrix();
  const FemModel model = BuildFemModel(both, Material()).value();
  ModalAnalysisOptions options;
  options.num_modes = 8;
  const StatusOr<LinearModes> modes = ComputeLinearModes(model, options);
  ASSERT_FALSE(modes.ok());
  // The second part's six rigid modes are zero-energy modes beyond the whole body's six.
  EXPECT_THAT(modes.status().message(), HasSubstr("near-zero eigenvalues"));
  EXPECT_THAT(modes.status().message(), HasSubstr("not one connected free body"));
}

TEST(ComputeLinearModes, RejectsInvalidOptions) {
  const FemModel model = SmallBox();
  ModalAnalysisOptions options;
  options.num_modes = 0;
  EXPECT_THAT(ComputeLinearModes(model, options).status().message(), HasSubstr("num_modes = 0"));
  options.num_modes = 3 * model.num_vertices();
  EXPECT_THAT(ComputeLinearModes(model, options).status().message(), HasSubstr("DOFs"));
  options = ModalAnalysisOptions();
  options.tolerance = 0;
  EXPECT_THAT(ComputeLinearModes(model, options).status().message(), HasSubstr("tolerance = 0"));
  options = ModalAnalysisOptions();
  options.max_iterations = 0;
  EXPECT_THAT(ComputeLinearModes(model, options).status().message(), HasSubstr("max_iterations = 0"));
  options = ModalAnalysisOptions();
  options.relative_shift = -1;
  EXPECT_THAT(ComputeLinearModes(model, options).status().message(), HasSubstr("relative_shift = -1"));
  options = ModalAnalysisOptions();
  options.rigid_threshold = 2;
  EXPECT_THAT(ComputeLinearModes(model, options).status().message(), HasSubstr("rigid_threshold = 2"));
}

TEST(ComputeLinearModes, ReportsNonConvergence) {
  const FemModel model = SmallBox();
  ModalAnalysisOptions options;
  options.num_modes = 20;
  options.max_iterations = 1;
  options.tolerance = 1e-14;
  const StatusOr<LinearModes> modes = ComputeLinearModes(model, options);
  ASSERT_FALSE(modes.ok());
  EXPECT_THAT(modes.status().message(), HasSubstr("did not converge"));
}

// Free-free Euler–Bernoulli beam: f₁ = (β₁L)² / (2π L²) · √(E I / (ρ A)), β₁L = 4.7300407.
double EulerBernoulliFirstBendingHz(const Material& material, double length, double side) {
  const double area = side * side, inertia = side * side * side * side / 12.0;
  const double beta_l = 4.730040745;
  return beta_l * beta_l / (2 * kPi * length * length) *
         std::sqrt(material.youngs_modulus * inertia / (material.density * area));
}

// Relative error of the first bending frequency of a 1 m × 5 cm × 5 cm beam with n cells
// across the section and 10 n along it. ν = 0: Euler–Bernoulli's uniaxial-stress bending
// stiffness E I holds without lateral-contraction effects.
double BeamFirstBendingError(int n) {
  Material material;
  material.youngs_modulus = 1e6;
  material.poisson_ratio = 0.0;
  material.density = 1000;
  const double length = 1.0, side = 0.05;
  const FemModel model =
      BuildFemModel(MakeBoxTetMesh({20 * n, n, n}, {length, side, side}), material).value();
  ModalAnalysisOptions options;
  options.num_modes = 2;  // the two degenerate first bending modes (square section)
  const LinearModes modes = ComputeLinearModes(model, options).value();
  EXPECT_EQ(modes.num_rigid_modes, 6);
  const double expected = EulerBernoulliFirstBendingHz(material, length, side);
  std::printf("beam %d×%d×%d: f1 = %.5f Hz, f2 = %.5f Hz, Euler–Bernoulli %.5f Hz, error %.3f%%\n", 20 * n, n, n,
              modes.frequencies_hz(0), modes.frequencies_hz(1), expected,
              100 * (modes.frequencies_hz(0) / expected - 1));
  return std::abs(modes.frequencies_hz(0) / expected - 1);
}

TEST(ComputeLinearModes, SlenderBeamMatchesEulerBernoulliAndConverges) {
  const double coarse = BeamFirstBendingError(3);
  const double medium = BeamFirstBendingError(4);
  const double fine = BeamFirstBendingError(5);
  EXPECT_LT(medium, coarse);
  EXPECT_LT(fine, medium);
  EXPECT_LT(fine, 0.05);
}

}  // namespace
}  // namespace deformplan
