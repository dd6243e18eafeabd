#include "core/fem/modal_derivatives.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <tbb/global_control.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/fem/mass_orthogonal_basis.h"
#include "core/fem/stvk.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

FemModel TestModel() {
  Material material;
  material.youngs_modulus = 1e5;
  material.poisson_ratio = 0.3;
  return BuildFemModel(MakeBoxTetMesh({4, 2, 2}, {0.8, 0.3, 0.2}), material).value();
}

LinearModes TestModes(const FemModel& model, int r) {
  ModalAnalysisOptions options;
  options.num_modes = r;
  return ComputeLinearModes(model, options).value();
}

// The free body's nonlinear static response to the load α K v, with the load's rigid part
// balanced by a mass-proportional rigid body force M R μ and the rigid motion fixed by RᵀMu = 0:
//   f(u) + M R μ = α K v,  RᵀM u = 0.
// Solved by dense Newton from u = α v; independent of the sparse solver under test.
Eigen::VectorXd StaticResponse(const FemModel& model, const Eigen::MatrixXd& rigid, const Eigen::VectorXd& v,
                               double alpha) {
  const int n = static_cast<int>(v.size());
  const Eigen::MatrixXd mass_rigid = model.mass * rigid;
  const Eigen::VectorXd load = alpha * (model.stiffness * v);
  Eigen::VectorXd u = alpha * v;
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(6);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(n + 6, n + 6);
  jacobian.topRightCorner(n, 6) = mass_rigid;
  jacobian.bottomLeftCorner(6, n) = mass_rigid.transpose();
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::VectorXd residual(n + 6);
    residual << StvkInternalForce(model, u) + mass_rigid * mu - load, mass_rigid.transpose() * u;
    // Round-off floor of the assembled force is ~1e-13 · |load| here; Newton reaches it in 3–4 steps.
    if (residual.norm() < 1e-11 * load.norm()) return u;
    jacobian.topLeftCorner(n, n) = Eigen::MatrixXd(StvkTangentStiffness(model, u));
    const Eigen::VectorXd step = jacobian.partialPivLu().solve(residual);
    u -= step.head(n);
    mu -= step.tail(6);
  }
  ADD_FAILURE() << "Newton did not converge for alpha = " << alpha;
  return u;
}

// (u(α) + u(−α)) / α² = Ψ(v, v) + O(α²): the second-order term of the static response.
Eigen::VectorXd SecondOrderResponse(const FemModel& model, const Eigen::MatrixXd& rigid, const Eigen::VectorXd& v,
                                    double alpha) {
  return (StaticResponse(model, rigid, v, alpha) + StaticResponse(model, rigid, v, -alpha)) / (alpha * alpha);
}

// Amplitude giving a peak displacement of 1% of the body's length 0.8 m.
double TestAmplitude(const Eigen::VectorXd& v) { return 0.008 / v.cwiseAbs().maxCoeff(); }

TEST(ComputeModalDerivatives, SolveTheProjectedSystemAndAreRigidFree) {
  const FemModel model = TestModel();
  const LinearModes modes = TestModes(model, 4);
  const ModalDerivatives derivatives = ComputeModalDerivatives(model, modes.modes).value();
  ASSERT_EQ(derivatives.derivatives.cols(), 10);
  const Eigen::MatrixXd rigid = RigidModes(model);
  EXPECT_LT((rigid.transpose() * model.mass * derivatives.derivatives).norm(),
            1e-10 * derivatives.derivatives.norm());
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j) {
      // The unbatched contraction is a separate code path from the batched right-hand sides.
      const Eigen::VectorXd force = StvkRestHessianContraction(model, modes.modes.col(i), modes.modes.col(j));
      const Eigen::VectorXd projected_rhs = -(force - model.mass * (rigid * (rigid.transpose() * force)));
      const Eigen::VectorXd psi = derivatives.derivatives.col(derivatives.PairColumn(i, j));
      EXPECT_EQ(derivatives.PairColumn(i, j), derivatives.PairColumn(j, i));
      EXPECT_LT((model.stiffness * psi - projected_rhs).norm(), 1e-9 * projected_rhs.norm()) << i << j;
    }
}

TEST(ComputeModalDerivatives, MatchSecondOrderStaticResponseOfNonlinearStvk) {
  const FemModel model = TestModel();
  const LinearModes modes = TestModes(model, 3);
  const ModalDerivatives derivatives = ComputeModalDerivatives(model, modes.modes).value();
  const Eigen::MatrixXd rigid = RigidModes(model);
  auto psi = [&](int i, int j) { return derivatives.derivatives.col(derivatives.PairColumn(i, j)); };
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXd phi = modes.modes.col(i);
    const double alpha = TestAmplitude(phi);
    const double error = (SecondOrderResponse(model, rigid, phi, alpha) - psi(i, i)).norm();
    const double error_half = (SecondOrderResponse(model, rigid, phi, alpha / 2) - psi(i, i)).norm();
    EXPECT_LT(error, 1e-2 * psi(i, i).norm()) << "mode " << i;
    EXPECT_LT(error_half, 0.35 * error) << "mode " << i << ": the O(α²) remainder must shrink ~4×";
  }
  // Mixed pairs by polarization: Ψ_ij = (Ψ(φi+φj, φi+φj) − Ψ(φi−φj, φi−φj)) / 4.
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const Eigen::VectorXd sum = modes.modes.col(i) + modes.modes.col(j);
      const Eigen::VectorXd difference = modes.modes.col(i) - modes.modes.col(j);
      const double alpha = std::min(TestAmplitude(sum), TestAmplitude(difference));
      const Eigen::VectorXd numeric =
          (SecondOrderResponse(model, rigid, sum, alpha) - SecondOrderResponse(model, rigid, difference, alpha)) / 4;
      EXPECT_LT((numeric - psi(i, j)).norm(), 1e-2 * psi(i, j).norm()) << "pair " << i << j;
    }
}

// The precompute of a scene's own body must give the same bits on every run and thread count
// (README, determinism): per-thread partial sums added in scheduling order did not.
TEST(ComputeModalDerivatives, AreBitIdenticalForAnyThreadCount) {
  const FemModel model =
      BuildFemModel(MakeBoxTetMesh({12, 6, 6}, {0.8, 0.3, 0.2}), Material()).value();
  const LinearModes modes = TestModes(model, 5);
  Eigen::MatrixXd reference;
  double energy = 0;
  for (const int threads : {1, 2, 3, 1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const StatusOr<ModalDerivatives> derivatives = ComputeModalDerivatives(model, modes.modes);
    ASSERT_TRUE(derivatives.ok()) << derivatives.status().message();
    if (reference.size() == 0) {
      reference = derivatives.value().derivatives;
      energy = StvkEnergy(model, modes.modes.col(0));
    }
    EXPECT_TRUE(derivatives.value().derivatives == reference) << threads << " threads";
    EXPECT_EQ(StvkEnergy(model, modes.modes.col(0)), energy) << threads << " threads";
  }
}

TEST(BuildExtendedBasis, IsMassOrthonormalRigidFreeAndStartsWithTheLinearModes) {
  const FemModel model = TestModel();
  const LinearModes modes = TestModes(model, 4);
  const ModalDerivatives derivatives = ComputeModalDerivatives(model, modes.modes).value();
  const Eigen::MatrixXd basis = BuildExtendedBasis(model, modes, derivatives, ExtendedBasisOptions()).value();
  ASSERT_GT(basis.cols(), 4);
  ASSERT_LE(basis.cols(), 4 + 10);
  const int k = static_cast<int>(basis.cols());
  EXPECT_LT((basis.transpose() * model.mass * basis - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-10);
  EXPECT_LT((RigidModes(model).transpose() * model.mass * basis).norm(), 1e-10);
  EXPECT_LT((basis.leftCols(4) - modes.modes).norm(), 1e-10 * modes.modes.norm());
  // Every derivative lies in the span (those dropped were dependent).
  const Eigen::MatrixXd& psi = derivatives.derivatives;
  EXPECT_LT((basis * (basis.transpose() * model.mass * psi) - psi).norm(), 1e-5 * psi.norm());

  ExtendedBasisOptions options;
  options.max_derivatives = 2;
  const Eigen::MatrixXd small = BuildExtendedBasis(model, modes, derivatives, options).value();
  EXPECT_EQ(small.cols(), 6);
  // The first derivative appended is Ψ_00, the pair with the smallest λ_i λ_j.
  const Eigen::VectorXd psi00 = psi.col(derivatives.PairColumn(0, 0));
  EXPECT_LT((small.leftCols(5) * (small.leftCols(5).transpose() * model.mass * psi00) - psi00).norm(),
            1e-10 * psi00.norm());
}

TEST(BuildExtendedBasis, RejectsInvalidOptionsAndMismatchedInputs) {
  const FemModel model = TestModel();
  const LinearModes modes = TestModes(model, 2);
  const ModalDerivatives derivatives = ComputeModalDerivatives(model, modes.modes).value();
  ExtendedBasisOptions options;
  options.max_derivatives = -1;
  EXPECT_THAT(BuildExtendedBasis(model, modes, derivatives, options).status().message(),
              HasSubstr("max_derivatives = -1"));
  options = ExtendedBasisOptions();
  options.relative_drop_tolerance = 0;
  EXPECT_THAT(BuildExtendedBasis(model, modes, derivatives, options).status().message(),
              HasSubstr("relative_drop_tolerance = 0"));
  const LinearModes three = TestModes(model, 3);
  EXPECT_FALSE(BuildExtendedBasis(model, three, derivatives, ExtendedBasisOptions()).ok());
  EXPECT_THAT(ComputeModalDerivatives(model, Eigen::MatrixXd(5, 2)).status().message(), HasSubstr("5 × 2"));
}

}  // namespace
}  // namespace deformplan
