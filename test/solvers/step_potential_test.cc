// The step's incremental potential against central differences, and its gradient against the
// plan's C_EOM residual (a separate code path: residuals/eom_residual.cc), on the linear modal
// and the rotation-strain models.
#include "solvers/step_potential.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "core/fem/fem.h"
#include "core/mesh/box_tet_mesh.h"
#include "core/model/rs_model.h"
#include "core/world/fluid_drag.h"
#include "residuals/eom_residual.h"
#include "test/testing/dense_modes.h"
#include "test/testing/rigid_box_body.h"
#include "test/testing/stiff_box.h"

namespace deformplan {
namespace {

constexpr double kStep = 0.02;

// The rotation-strain model of a small beam (the gallery's model), with gravity and modes
// of unit maximum displacement, so u of order 0.3 is a large deformation.
std::unique_ptr<ReducedModel> MakeRsBeam() {
  Material material;
  material.youngs_modulus = 1e5;
  material.poisson_ratio = 0.4;
  StatusOr<FemModel> fem = BuildFemModel(MakeBoxTetMesh({3, 1, 1}, {0.6, 0.2, 0.2}), material);
  CHECK(fem.ok()) << fem.status().message();
  Eigen::MatrixXd basis = testing::ComputeDenseModes(fem.value(), 3).basis;
  for (int k = 0; k < basis.cols(); ++k) basis.col(k) /= basis.col(k).cwiseAbs().maxCoeff();
  RsModelOptions options;
  options.gravity = Eigen::Vector3d(0, 0, -9.81);
  StatusOr<std::unique_ptr<RsModel>> model = RsModel::CreateExact(fem.value(), basis, options);
  CHECK(model.ok()) << model.status().message();
  return std::move(model).value();
}

struct Fixture {
  std::unique_ptr<ReducedModel> model;
  KineticSum kinetic;
  Eigen::VectorXd control;
  Eigen::VectorXd current, previous, p;
  HeldForces held;

  explicit Fixture(std::unique_ptr<ReducedModel> m) : model(std::move(m)) {
    // A cubature-like subset with uneven weights, so the weights are exercised.
    kinetic.vertices = {0, 2, 3, 5, 7};
    kinetic.weights = Eigen::VectorXd::LinSpaced(5, 0.5, 2.5);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const auto random = [&](double scale) {
      return Eigen::VectorXd::NullaryExpr(model->dof(), [&] { return scale * unit(rng); }).eval();
    };
    control = Eigen::VectorXd::LinSpaced(model->num_modes(), 3.0, -2.0);
    // Rotations of about a radian, so the rotation's curvature matters.
    current = random(0.8);
    current.head(model->num_modes()) *= 1e-3;
    previous = current + random(0.05);
    p = current + random(0.1);
    held.vertices = {1, 6};
    held.forces = Eigen::Matrix3Xd::NullaryExpr(3, 2, [&] { return 20.0 * unit(rng); });
  }
};

// ∇E against central differences of E, and the Hessian against central differences of ∇E.
void ExpectDerivativesMatchCentralDifferences(const Fixture& f) {
  const StepPotential potential(*f.model, f.kinetic, kStep, f.control, f.current, f.previous,
                                nullptr);
  Eigen::VectorXd g;
  Eigen::MatrixXd h;
  potential.Gradient(f.p, f.held, &g, &h);
  const int n = f.model->dof();
  const double eps = 1e-6;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd plus = f.p, minus = f.p;
    plus[k] += eps;
    minus[k] -= eps;
    const double numeric = (potential.Energy(plus, f.held, nullptr) -
                            potential.Energy(minus, f.held, nullptr)) / (2 * eps);
    EXPECT_NEAR(g[k], numeric, 1e-6 * (1 + std::abs(numeric))) << "coordinate " << k;
    Eigen::VectorXd g_plus, g_minus;
    potential.Gradient(plus, f.held, &g_plus, nullptr);
    potential.Gradient(minus, f.held, &g_minus, nullptr);
    const Eigen::VectorXd column = (g_plus - g_minus) / (2 * eps);
    EXPECT_LT((h.col(k) - column).norm(), 1e-6 * (1 + column.norm())) << "column " << k;
  }
  EXPECT_LT((h - h.transpose()).norm(), 1e-9 * h.norm());  // A Hessian without drag.
}

TEST(StepPotential, GradientAndHessianMatchCentralDifferences) {
  ExpectDerivativesMatchCentralDifferences(Fixture(testing_util::MakeStiffBox()));
}

TEST(StepPotential, GradientAndHessianMatchCentralDifferencesOnTheRsModel) {
  // The replays run the RS model, whose vertex Hessians (ContractVertexHessians) enter both
  // the kinetic term's curvature and the held contact forces'.
  ExpectDerivativesMatchCentralDifferences(Fixture(MakeRsBeam()));
}

void ExpectGradientIsTheEomResidualsForceMinusTheControl(const Fixture& f) {
  const StepPotential potential(*f.model, f.kinetic, kStep, f.control, f.current, f.previous,
                                nullptr);
  EomWeights weights;
  weights.kinetic_vertices = f.kinetic.vertices;
  weights.kinetic_weights = f.kinetic.weights;
  const EomResidual residual(
      *f.model, weights,
      EomFrameData{kStep, Eigen::VectorXd::Zero(f.model->num_modes()), f.held.vertices,
                   f.held.forces, nullptr},
      false);
  const double* blocks[] = {f.p.data(), f.current.data(), f.previous.data()};
  Eigen::VectorXd expected = residual.Force(blocks);
  expected.head(f.model->num_modes()) -= f.control;
  Eigen::VectorXd g;
  potential.Gradient(f.p, f.held, &g, nullptr);
  EXPECT_LT((g - expected).lpNorm<Eigen::Infinity>(), 1e-9 * expected.lpNorm<Eigen::Infinity>());
}

TEST(StepPotential, GradientIsTheEomResidualsForceMinusTheControl) {
  ExpectGradientIsTheEomResidualsForceMinusTheControl(Fixture(testing_util::MakeStiffBox()));
  ExpectGradientIsTheEomResidualsForceMinusTheControl(Fixture(MakeRsBeam()));
}

TEST(StepPotential, DragEntersTheGradientAndItsJacobian) {
  // A rigid box moving into still water: the drag's Jacobian (not symmetric) against central
  // differences of the gradient, and the external force against FluidDrag itself.
  const testing_util::RigidBoxBody box =
      testing_util::MakeRigidBoxBody({1, 1, 1}, {0.3, 0.2, 0.2}, 8.0, Eigen::Vector3d::Zero());
  StatusOr<FluidDrag> drag =
      FluidDrag::Create(*box.model, box.patches.triangles,
                        Eigen::VectorXd::Ones(box.patches.num_patches()), FluidDragOptions(), kStep);
  ASSERT_TRUE(drag.ok()) << drag.status().message();
  KineticSum kinetic;
  kinetic.vertices.resize(box.model->num_vertices());
  std::iota(kinetic.vertices.begin(), kinetic.vertices.end(), 0);
  kinetic.weights = Eigen::VectorXd::Ones(box.model->num_vertices());
  const int n = box.model->dof();
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(0);
  Eigen::VectorXd current = Eigen::VectorXd::Zero(n), previous = current, p = current;
  previous[0] = -0.02;
  p << 0.03, 0.004, -0.002, 0.1, -0.05, 0.2;
  const StepPotential potential(*box.model, kinetic, kStep, none, current, previous,
                                &drag.value());
  HeldForces held;
  held.forces.resize(3, 0);
  Eigen::VectorXd g, q, from_gradient;
  Eigen::MatrixXd h;
  potential.Gradient(p, held, &g, &h, &from_gradient);
  drag.value().Evaluate(p, current, &q, nullptr, nullptr);
  EXPECT_GT(q.norm(), 1.0);  // The drag is not negligible here.
  EXPECT_EQ((potential.ExternalForce(p) - q).norm(), 0.0);
  EXPECT_EQ((from_gradient - q).norm(), 0.0);
  const double eps = 1e-7;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd plus = p, minus = p, g_plus, g_minus;
    plus[k] += eps;
    minus[k] -= eps;
    potential.Gradient(plus, held, &g_plus, nullptr);
    potential.Gradient(minus, held, &g_minus, nullptr);
    const Eigen::VectorXd column = (g_plus - g_minus) / (2 * eps);
    EXPECT_LT((h.col(k) - column).norm(), 1e-5 * (1 + column.norm())) << "column " << k;
  }
}

}  // namespace
}  // namespace deformplan
