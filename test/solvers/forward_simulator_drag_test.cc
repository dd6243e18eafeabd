// The forward simulator with fluid drag as its external force: a rigid box coasting through
// still water against the closed form of quadratic drag.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <utility>

#include "core/world/fluid_drag.h"
#include "solvers/forward_simulator.h"
#include "test/testing/rigid_box_body.h"

namespace deformplan {
namespace {

using testing_util::MakeRigidBoxBody;
using testing_util::RigidBoxBody;

// A 0.3 × 0.2 × 0.2 m box of 8 kg moving along x: its front face has A = 0.04 m², and with
// ρ = 1000 kg/m³ the drag rate k = ρ A / m is 5 /m.
const Eigen::Vector3d kSize(0.3, 0.2, 0.2);
constexpr double kMass = 8.0;      // m, kg.
constexpr double kDensity = 1000;  // ρ, kg/m³.
constexpr double kSpeed = 1.0;     // v0, m/s.
constexpr double kDuration = 0.2;  // T, s: k v0 T = 1, so v(T) = v0 / 2.

RigidBoxBody Box() { return MakeRigidBoxBody({1, 1, 1}, kSize, kMass, Eigen::Vector3d::Zero()); }

Environment NoObstacles() { return std::move(Environment::Create(std::nullopt, {}).value()); }

// Centre-of-mass velocities v_i = (c_i − c_{i−1}) / h (c is the model's centre of mass) for a
// box starting at c = 0 with velocity v0 e_x, over T, under `drag` (null: none). 3 × (S + 1).
Eigen::Matrix3Xd CoastingVelocities(const RigidBoxBody& box, double time_step,
                                    const GeneralizedForce* drag) {
  const ReducedModel& model = *box.model;
  ForwardSimulationOptions options;
  options.time_step = time_step;
  options.friction = 0.7;  // Unused: no obstacles.
  options.contact_distance = 1e-3;
  const Environment environment = NoObstacles();
  StatusOr<ForwardSimulator> simulator =
      ForwardSimulator::Create(model, environment, options, SimulationCoupling{{}, drag, {}, {}});
  CHECK(simulator.ok()) << simulator.status().message();
  const Eigen::VectorXd p_0 = Eigen::VectorXd::Zero(model.dof());
  Eigen::VectorXd p_previous = p_0;
  p_previous[model.layout().c()] = -time_step * kSpeed;
  const int num_steps = static_cast<int>(std::lround(kDuration / time_step));
  const auto result =
      simulator.value().Run(p_0, p_previous, MakeZeroController(model.num_modes()), num_steps);
  CHECK(result.ok()) << result.status().message();
  EXPECT_TRUE(result.value().AllConverged()) << result.value().BriefReport();
  EXPECT_TRUE(result.value().steps.empty() || result.value().steps.back().contacts.empty());
  const Eigen::MatrixXd& trajectory = result.value().trajectory;
  Eigen::Matrix3Xd velocities(3, trajectory.cols());
  velocities.col(0) = Eigen::Vector3d(kSpeed, 0, 0);
  for (Eigen::Index i = 1; i < trajectory.cols(); ++i)
    velocities.col(i) = (trajectory.col(i) - trajectory.col(i - 1)).segment<3>(model.layout().c()) /
                        time_step;
  return velocities;
}

FluidDrag Drag(const RigidBoxBody& box, double time_step, const Eigen::Vector3d& fluid_velocity) {
  FluidDragOptions options;
  options.density = kDensity;
  options.fluid_velocity = fluid_velocity;
  StatusOr<FluidDrag> drag =
      FluidDrag::Create(*box.model, box.patches.triangles,
                        Eigen::VectorXd::Ones(box.patches.num_patches()), options, time_step);
  CHECK(drag.ok()) << drag.status().message();
  return std::move(drag).value();
}

TEST(ForwardSimulatorDrag, CoastingBoxDeceleratesAsQuadraticDragClosedForm) {
  // Only the front face meets the fluid (the back face recedes, φ(s ≤ 0) = 0; the side faces
  // move tangentially, s = 0), so m dv/dt = −ρ A v²: v(t) = v0 / (1 + k v0 t), k = ρ A / m.
  // Backward Euler solves m (v_{i+1} − v_i) / h = −ρ A v_{i+1}², whose global error obeys
  // e' = −2 k v e + (h / 2) v'' to first order in h, v'' = 2 k² v³; with u = 1 + k v0 t,
  // (e u²)' = h k² v0³ / u gives e(t) = h k v0² ln(u) / u². The O(h²) remainder is about
  // h k v0 = 0.5 % of e at h = 1e-3 s, so the measured error must match e to 1 %, and halve
  // with h.
  const RigidBoxBody box = Box();
  const double k = kDensity * kSize.y() * kSize.z() / kMass;
  double previous_error = 0;
  for (const double h : {1e-3, 5e-4}) {
    SCOPED_TRACE(h);
    const FluidDrag drag = Drag(box, h, Eigen::Vector3d::Zero());
    const Eigen::Matrix3Xd velocities = CoastingVelocities(box, h, &drag);
    ASSERT_EQ(velocities.cols(), std::lround(kDuration / h) + 1);
    for (Eigen::Index i = 1; i < velocities.cols(); ++i) {
      const double u = 1 + k * kSpeed * i * h;
      const double predicted_error = h * k * kSpeed * kSpeed * std::log(u) / (u * u);
      const double error = velocities(0, i) - kSpeed / u;
      EXPECT_NEAR(error, predicted_error, 0.01 * predicted_error) << "frame " << i;
      EXPECT_LT(velocities.col(i).tail<2>().lpNorm<Eigen::Infinity>(), 1e-12) << "frame " << i;
    }
    const double final_error = velocities(0, velocities.cols() - 1) - kSpeed / (1 + k * kDuration);
    if (previous_error > 0) {
      EXPECT_NEAR(previous_error / final_error, 2.0, 0.02);
    }
    previous_error = final_error;
  }
}

TEST(ForwardSimulatorDrag, BoxCoastsAtConstantVelocityWithoutRelativeFlow) {
  // No external force (the default), or water flowing along with the box: nothing acts, so
  // backward Euler keeps v0 up to Newton's tolerance (|g| ≤ 1e-10 F: ~1e-13 m/s per step) and
  // the rounding of (c_i − c_{i−1}) / h (~1e-13 m/s).
  const RigidBoxBody box = Box();
  constexpr double kStep = 1e-3;
  const FluidDrag comoving = Drag(box, kStep, Eigen::Vector3d(kSpeed, 0, 0));
  for (const GeneralizedForce* force : {static_cast<const GeneralizedForce*>(nullptr),
                                        static_cast<const GeneralizedForce*>(&comoving)}) {
    SCOPED_TRACE(force ? "comoving fluid" : "no external force");
    const Eigen::Matrix3Xd velocities = CoastingVelocities(box, kStep, force);
    for (Eigen::Index i = 0; i < velocities.cols(); ++i)
      EXPECT_LT((velocities.col(i) - Eigen::Vector3d(kSpeed, 0, 0)).lpNorm<Eigen::Infinity>(),
                1e-9)
          << "frame " << i;
  }
}

}  // namespace
}  // namespace deformplan
