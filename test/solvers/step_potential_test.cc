// The step's incremental potential against central differences, and its gradient against the
// plan's C_EOM residual (a separate code path: residuals/eom_residual.cc).
#include "solvers/step_potential.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "core/world/fluid_drag.h"
#include "residuals/eom_residual.h"
#include "test/testing/rigid_box_body.h"
#include "test/testing/stiff_box.h"

namespace deformplan {
namespace {

constexpr double kStep = 0.02;

struct Fixture {
  std::unique_ptr<LinearModalModel> model = testing_util::MakeStiffBox();
  KineticSum kinetic;
  Eigen::VectorXd control = Eigen::Vector2d(3.0, -2.0);
  Eigen::VectorXd current, previous, p;
  HeldForces held;

  Fixture() {
    // A cubature-like subset with uneven weights, so the weights are exercised.
    kinetic.vertices = {0, 2, 3, 5, 7};
    kinetic.weights = Eigen::VectorXd::LinSpaced(5, 0.5, 2.5);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const auto random = [&](double scale) {
      return Eigen::VectorXd::NullaryExpr(model->dof(), [&] { return scale * unit(rng); }).eval();
    };
    // Rotations of about a radian, so the rotation's curvature matters.
    current = random(0.8);
    current.head(2) *= 1e-3;
    previous = current + random(0.05);
    p = current + random(0.1);
    held.vertices = {1, 6};
    held.forces = Eigen::Matrix3Xd::NullaryExpr(3, 2, [&] { return 20.0 * unit(rng); });
  }
};

TEST(StepPotential, GradientAndHessianMatchCentralDifferences) {
  Fixture f;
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

TEST(StepPotential, GradientIsTheEomResidualsForceMinusTheControl) {
  Fixture f;
  const StepPotential potential(*f.model, f.kinetic, kStep, f.control, f.current, f.previous,
                                nullptr);
  EomWeights weights;
  weights.kinetic_vertices = f.kinetic.vertices;
  weights.kinetic_weights = f.kinetic.weights;
  const EomResidual residual(
      *f.model, weights,
      EomFrameData{kStep, Eigen::VectorXd::Zero(2), f.held.vertices, f.held.forces, nullptr},
      false);
  const double* blocks[] = {f.p.data(), f.current.data(), f.previous.data()};
  Eigen::VectorXd expected = residual.Force(blocks);
  expected.head(2) -= f.control;
  Eigen::VectorXd g;
  potential.Gradient(f.p, f.held, &g, nullptr);
  EXPECT_LT((g - expected).lpNorm<Eigen::Infinity>(), 1e-9 * expected.lpNorm<Eigen::Infinity>());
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
