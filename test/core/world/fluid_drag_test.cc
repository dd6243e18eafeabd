#include "core/world/fluid_drag.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/mesh/box_tet_mesh.h"
#include "core/mesh/surface_patches.h"
#include "test/testing/cost_function_checker.h"
#include "test/testing/generalized_force_cost.h"
#include "test/testing/rigid_box_body.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

using testing_util::RandomVector;
using testing_util::RigidPose;

TEST(DragMagnitude, IsZeroBackwards_SquareForwards_AndC2InBetween) {
  const double eps = 0.02;
  double slope = 1.0;
  for (double s : {-3.0, -eps, -1e-9, 0.0}) {
    EXPECT_EQ(DragMagnitude(s, eps, &slope), 0.0) << s;
    EXPECT_EQ(slope, 0.0) << s;
  }
  for (double s : {eps, 1.5 * eps, 4.0}) {
    EXPECT_DOUBLE_EQ(DragMagnitude(s, eps, &slope), s * s) << s;
    EXPECT_DOUBLE_EQ(slope, 2.0 * s) << s;
  }
  // Inside the blend: 0 ≤ φ ≤ s², the slope matches central differences, and the second
  // derivative (differences of the slope) joins 0 at s = 0 and 2 at s = ε.
  const double step = 1e-7;
  for (double t : {0.1, 0.37, 0.5, 0.8, 0.99}) {
    const double s = t * eps;
    const double value = DragMagnitude(s, eps, &slope);
    EXPECT_GE(value, 0.0);
    EXPECT_LE(value, s * s);
    const double numeric =
        (DragMagnitude(s + step, eps, nullptr) - DragMagnitude(s - step, eps, nullptr)) /
        (2 * step);
    EXPECT_NEAR(slope, numeric, 1e-7 * std::max(1.0, std::abs(slope))) << s;
  }
  auto curvature = [&](double s) {
    double up = 0, down = 0;
    DragMagnitude(s + step, eps, &up);
    DragMagnitude(s - step, eps, &down);
    return (up - down) / (2 * step);
  };
  EXPECT_NEAR(curvature(1e-5 * eps), 0.0, 1e-3);
  EXPECT_NEAR(curvature((1 - 1e-5) * eps), 2.0, 1e-3);
}

TEST(FluidDragOptions, RejectsBadFieldsByName) {
  std::string why;
  FluidDragOptions options;
  EXPECT_TRUE(options.IsValid(&why));
  options.density = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("density"), std::string::npos);
  options = FluidDragOptions();
  options.smoothing_velocity = -1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("smoothing_velocity"), std::string::npos);
  options = FluidDragOptions();
  options.fluid_velocity.x() = NAN;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("fluid_velocity"), std::string::npos);
}

TEST(FluidDrag, CreateRejectsBadInput) {
  const auto model = testing_util::MakeSmallLinearModel();
  const auto patches = ExtractSurfacePatches(MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2}));
  ASSERT_TRUE(patches.ok());
  const Eigen::Matrix3Xi& t = patches.value().triangles;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(t.cols());
  EXPECT_TRUE(FluidDrag::Create(*model, t, ones, FluidDragOptions(), 0.05).ok());
  EXPECT_FALSE(FluidDrag::Create(*model, t, ones, FluidDragOptions(), 0.0).ok());
  EXPECT_FALSE(FluidDrag::Create(*model, t, ones.head(3), FluidDragOptions(), 0.05).ok());
  EXPECT_FALSE(FluidDrag::Create(*model, t, -ones, FluidDragOptions(), 0.05).ok());
  Eigen::Matrix3Xi bad = t;
  bad(1, 0) = model->num_vertices();
  EXPECT_FALSE(FluidDrag::Create(*model, bad, ones, FluidDragOptions(), 0.05).ok());
}

// The generalized drag of a deforming, rotating body in a flow, with uneven patch weights (as
// a cubature has): ∂Q/∂p_{i+1} and ∂Q/∂p_i against central differences at random steps.
TEST(FluidDrag, JacobiansMatchFiniteDifferences) {
  const auto model = testing_util::MakeSmallLinearModel();
  const auto patches = ExtractSurfacePatches(MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2}));
  ASSERT_TRUE(patches.ok());
  std::mt19937 rng(7);
  const int k = patches.value().num_patches();
  const Eigen::VectorXd weights = (RandomVector(k, 1.0, &rng).array() + 1.5).matrix();
  FluidDragOptions options;
  options.fluid_velocity = Eigen::Vector3d(0.3, -0.2, 0.1);
  options.smoothing_velocity = 0.05;
  const auto drag = FluidDrag::Create(*model, patches.value().triangles, weights, options, 0.05);
  ASSERT_TRUE(drag.ok()) << drag.status().message();
  const testing_util::GeneralizedForceCost cost(drag.value(), model->dof());
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd now = RandomVector(model->dof(), 0.5, &rng);
    const Eigen::VectorXd next = now + RandomVector(model->dof(), 0.05, &rng);
    testing_util::ExpectJacobiansMatchFiniteDifferences(cost, {next, now}, 1e-6);
  }
}

// EvaluateAtVertices (the forward simulator's path: the drag's vertices behind other vertices
// of one evaluation, p_i's positions given, the curvature contracted by the caller) against
// Evaluate, whose Jacobian the test above checks by finite differences.
TEST(FluidDrag, EvaluateAtVerticesMatchesEvaluate) {
  const auto model = testing_util::MakeSmallLinearModel();
  const auto patches = ExtractSurfacePatches(MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2}));
  ASSERT_TRUE(patches.ok());
  std::mt19937 rng(11);
  const int k = patches.value().num_patches();
  const Eigen::VectorXd weights = (RandomVector(k, 1.0, &rng).array() + 1.5).matrix();
  FluidDragOptions options;
  options.fluid_velocity = Eigen::Vector3d(0.3, -0.2, 0.1);
  const auto drag = FluidDrag::Create(*model, patches.value().triangles, weights, options, 0.05);
  ASSERT_TRUE(drag.ok()) << drag.status().message();
  const std::vector<int>& drag_vertices = drag.value().vertices();
  std::vector<int> vertices = {2, 0, 5};  // Other sums' vertices first.
  vertices.insert(vertices.end(), drag_vertices.begin(), drag_vertices.end());
  const Eigen::VectorXd now = RandomVector(model->dof(), 0.5, &rng);
  const Eigen::VectorXd next = now + RandomVector(model->dof(), 0.05, &rng);
  VertexEvaluation at_next, at_now;
  model->EvaluateVertices(next, vertices, Derivatives::kFirst, &at_next);
  model->EvaluateVertices(now, drag_vertices, Derivatives::kNone, &at_now);
  Eigen::VectorXd q;
  Eigen::MatrixXd first_order;
  Eigen::Matrix3Xd vertex_forces;
  drag.value().EvaluateAtVertices(at_next, 3, at_now.positions, &q, &first_order,
                                  &vertex_forces);
  Eigen::MatrixXd curvature;
  model->ContractVertexHessians(next, drag_vertices, vertex_forces, &curvature);
  Eigen::VectorXd q_expected;
  Eigen::MatrixXd d_next_expected;
  drag.value().Evaluate(next, now, &q_expected, &d_next_expected, nullptr);
  EXPECT_GT(q_expected.norm(), 0.0);
  EXPECT_LE((q - q_expected).norm(), 1e-12 * q_expected.norm());
  EXPECT_LE((first_order + curvature - d_next_expected).norm(), 1e-12 * d_next_expected.norm());
  Eigen::VectorXd q_alone;
  drag.value().EvaluateAtVertices(at_next, 3, at_now.positions, &q_alone, nullptr,
                                  &vertex_forces);
  EXPECT_EQ(q_alone, q);
}

// A flat plate (0.3 × 0.2 × 0.01 m), rotated, moving at speed v along its normal n, against
// its normal, and along its length t.
struct PlateMotion {
  testing_util::RigidBoxBody plate =
      testing_util::MakeRigidBoxBody({3, 2, 1}, {0.3, 0.2, 0.01}, 1.0, Eigen::Vector3d::Zero());
  Eigen::Vector3d w = Eigen::Vector3d(0.4, -0.3, 0.7);
  Eigen::Matrix3d rotation = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  Eigen::Vector3d n = rotation.col(2), t = rotation.col(0);
  Eigen::Vector3d c = Eigen::Vector3d(0.5, 1.0, -2.0);
  double h = 0.02, v = 0.8;
  FluidDragOptions options;

  FluidDrag Drag() const {
    const auto drag =
        FluidDrag::Create(*plate.model, plate.patches.triangles,
                          Eigen::VectorXd::Ones(plate.patches.num_patches()), options, h);
    CHECK(drag.ok()) << drag.status().message();
    return drag.value();
  }
  // Patch forces for a step of velocity `velocity`, and the generalized force.
  Eigen::Matrix3Xd Forces(const Eigen::Vector3d& velocity, Eigen::VectorXd* generalized) const {
    const FluidDrag drag = Drag();
    const Eigen::VectorXd now = RigidPose(*plate.model, c, w);
    const Eigen::VectorXd next = RigidPose(*plate.model, c + h * velocity, w);
    drag.Evaluate(next, now, generalized, nullptr, nullptr);
    return drag.PatchForces(next, now);
  }
  // Patches whose rest normal is +z (the face that leads when moving along n).
  bool IsTop(int k) const {
    const Eigen::Matrix3Xd& x = plate.mesh.rest;
    const Eigen::Vector3i tri = plate.patches.triangles.col(k);
    const Eigen::Vector3d normal =
        (x.col(tri[1]) - x.col(tri[0])).cross(x.col(tri[2]) - x.col(tri[0]));
    return normal.normalized().z() > 0.5;
  }
};

TEST(FluidDrag, PlateMovingAlongItsNormalFeelsRhoAVSquared) {
  const PlateMotion m;
  Eigen::VectorXd q;
  const Eigen::Matrix3Xd forces = m.Forces(m.v * m.n, &q);
  const double rho_a_v2 = m.options.density * 0.3 * 0.2 * m.v * m.v;
  const Eigen::Vector3d expected = -rho_a_v2 * m.n;
  EXPECT_LT((forces.rowwise().sum() - expected).norm(), 1e-9 * rho_a_v2);
  // The generalized force's translation block is the net force (∂v_j/∂c = I).
  EXPECT_LT((q.segment<3>(m.plate.model->layout().c()) - expected).norm(), 1e-9 * rho_a_v2);
  // The other faces move tangentially (nᵀv is round-off: ~1e-17 m/s on the rotated plate) or
  // away from the fluid.
  for (int k = 0; k < forces.cols(); ++k)
    if (!m.IsTop(k)) {
      EXPECT_LE(forces.col(k).norm(), 1e-20 * rho_a_v2) << "patch " << k;
    }
}

TEST(FluidDrag, FacesMovingAwayFromTheFluidFeelNoDrag) {
  const PlateMotion m;
  Eigen::VectorXd q;
  const Eigen::Matrix3Xd forces = m.Forces(-m.v * m.n, &q);
  // Only the bottom face leads now; the top face, moving away, feels nothing.
  for (int k = 0; k < forces.cols(); ++k)
    if (m.IsTop(k)) {
      EXPECT_EQ(forces.col(k).norm(), 0.0) << "patch " << k;
    }
  const double rho_a_v2 = m.options.density * 0.3 * 0.2 * m.v * m.v;
  EXPECT_LT((forces.rowwise().sum() - rho_a_v2 * m.n).norm(), 1e-9 * rho_a_v2);
}

TEST(FluidDrag, TangentialMotionLoadsOnlyTheLeadingEdge) {
  const PlateMotion m;
  Eigen::VectorXd q;
  const Eigen::Matrix3Xd forces = m.Forces(m.v * m.t, &q);
  // The leading edge face (0.2 × 0.01 m) is all that meets the fluid; the top face slides
  // (nᵀv is round-off).
  const double rho_a_v2 = m.options.density * 0.2 * 0.01 * m.v * m.v;
  for (int k = 0; k < forces.cols(); ++k)
    if (m.IsTop(k)) {
      EXPECT_LE(forces.col(k).norm(), 1e-20 * rho_a_v2) << "patch " << k;
    }
  EXPECT_LT((forces.rowwise().sum() + rho_a_v2 * m.t).norm(), 1e-9 * rho_a_v2);
}

// Drag depends on the velocity relative to the fluid: a plate at rest in a flow of −v n feels
// what a plate moving at v n through still fluid feels.
TEST(FluidDrag, StillPlateInAFlowEqualsMovingPlateInStillFluid) {
  PlateMotion moving;
  Eigen::VectorXd q_moving, q_flow;
  moving.Forces(moving.v * moving.n, &q_moving);
  PlateMotion still;
  still.options.fluid_velocity = -still.v * still.n;
  still.Forces(Eigen::Vector3d::Zero(), &q_flow);
  EXPECT_LT((q_moving - q_flow).norm(), 1e-9 * q_moving.norm());
  EXPECT_GT(q_moving.norm(), 0.0);
}

}  // namespace
}  // namespace deformplan
