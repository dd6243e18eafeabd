#include "solvers/forward_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "core/model/linear_modal_model.h"
#include "test/testing/stiff_box.h"

namespace deformplan {
namespace {

using testing_util::MakeStiffBox;
using testing_util::StiffBoxStiffness;

constexpr double kGravity = 9.81;
constexpr double kStep = 0.01;  // h, s.

// Static sag bound: a vertex force F_j (Σ_j |F_j| ≤ 2 M g: gravity and the ground's support)
// drives mode k with |Σ_j Φ_jkᵀ F_j| ≤ 2 M g max_j |Φ_jk|, so at equilibrium |u_k| ≤ that / Λ_k
// and no vertex moves by more than Σ_k max_j |Φ_jk| |u_k| from its rigid position.
double SagBound(const LinearModalModel& model) {
  const Eigen::Vector2d stiffness = StiffBoxStiffness();
  double bound = 0;
  for (int k = 0; k < model.num_modes(); ++k) {
    const Eigen::Matrix3Xd mode =
        Eigen::Map<const Eigen::Matrix3Xd>(model.basis().col(k).data(), 3, model.num_vertices());
    const double largest = mode.colwise().norm().maxCoeff();
    bound += 2.0 * model.total_mass() * kGravity * largest * largest / stiffness[k];
  }
  return bound;
}

Eigen::VectorXd Pose(const ReducedModel& model, const Eigen::Vector3d& c) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(model.dof());
  p.segment<3>(model.layout().c()) = c;
  return p;
}

Environment Ground() { return std::move(Environment::Create(GroundPlane(), {}).value()); }

ForwardSimulationOptions Options(double friction = 0.5) {
  ForwardSimulationOptions options;
  options.time_step = kStep;
  options.friction = friction;
  options.contact_distance = 1e-3;
  return options;
}

Eigen::Vector3d Com(const ForwardSimulationResult& result, const ReducedModel& model, int frame) {
  return result.trajectory.col(frame).segment<3>(model.layout().c());
}

TEST(ForwardSimulator, FreeFallMatchesTheClosedForm) {
  // Backward Euler from rest: c_i = c_0 + g h² i (i + 1) / 2; u and w stay put.
  const auto model = MakeStiffBox();
  const Environment empty = std::move(Environment::Create(std::nullopt, {}).value());
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, empty, Options()).value());
  Eigen::VectorXd p_0 = Pose(*model, {0.2, -0.1, 3.0});
  p_0.segment<3>(model->layout().w()) = Eigen::Vector3d(0.3, -0.2, 0.5);
  const auto result = simulator.Run(p_0, p_0, MakeZeroController(2), 30);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ASSERT_TRUE(result.value().AllConverged()) << result.value().BriefReport();
  for (int i = 0; i <= 30; ++i) {
    Eigen::VectorXd expected = p_0;
    expected[model->layout().c() + 2] -= kGravity * kStep * kStep * i * (i + 1) / 2.0;
    EXPECT_LT((result.value().trajectory.col(i) - expected).lpNorm<Eigen::Infinity>(), 1e-10)
        << "frame " << i;
  }
}

TEST(ForwardSimulator, DroppedBoxComesToRestOnTheGround) {
  const auto model = MakeStiffBox();
  const Environment ground = Ground();
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, ground, Options()).value());
  const Eigen::VectorXd p_0 = Pose(*model, {0.0, 0.0, 0.15});  // Bottom 5 cm up.
  const auto run = simulator.Run(p_0, p_0, MakeZeroController(2), 40);
  ASSERT_TRUE(run.ok()) << run.status().message();
  const ForwardSimulationResult& result = run.value();
  ASSERT_TRUE(result.AllConverged()) << result.BriefReport();
  LOG(INFO) << result.BriefReport();

  const double sag = SagBound(*model);
  const Eigen::Vector3d c_end = Com(result, *model, 40);
  EXPECT_NEAR(c_end.z(), 0.1, sag);
  EXPECT_LT((c_end - Com(result, *model, 39)).norm() / kStep, 1e-6);  // At rest.
  // No vertex below the ground; the QCQP keeps gaps ≥ 0 up to its tolerance.
  VertexEvaluation eval;
  std::vector<int> all(8);
  for (int j = 0; j < 8; ++j) all[j] = j;
  model->EvaluateVertices(result.trajectory.col(40), all, Derivatives::kNone, &eval);
  EXPECT_GT(eval.positions.row(2).minCoeff(), -1e-9);
  // The ground carries the weight: at rest Σ f = −M g exactly (the c-rows of g = 0).
  const Eigen::Vector3d total = result.steps.back().forces.rowwise().sum();
  const double weight = model->total_mass() * kGravity;
  EXPECT_NEAR(total.z(), weight, 1e-6 * weight);
  EXPECT_NEAR(std::hypot(total.x(), total.y()), 0.0, 1e-6 * weight);
}

TEST(ForwardSimulator, SlidingBoxDeceleratesAtMuG) {
  // A box on the ground moving at 1 m/s along x: Coulomb sliding gives Σ f_x = −μ Σ f_n, and
  // Σ f_n = M (g + a_z), so a_x = −μ (g + a_z) while it slides; then static friction holds it.
  const double mu = 0.4, speed = 1.0;
  const auto model = MakeStiffBox();
  const Environment ground = Ground();
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, ground, Options(mu)).value());
  const Eigen::VectorXd p_0 = Pose(*model, {0.0, 0.0, 0.1});
  const Eigen::VectorXd p_previous = Pose(*model, {-speed * kStep, 0.0, 0.1});
  const int steps = 40;
  const auto run = simulator.Run(p_0, p_previous, MakeZeroController(2), steps);
  ASSERT_TRUE(run.ok()) << run.status().message();
  const ForwardSimulationResult& result = run.value();
  ASSERT_TRUE(result.AllConverged()) << result.BriefReport();
  LOG(INFO) << result.BriefReport();

  const double decrement = mu * kGravity * kStep;  // Velocity lost per sliding step.
  const int sliding_steps = static_cast<int>(std::floor(speed / decrement));  // 25.
  // Velocity after step i while sliding: speed − (i + 1) decrement, up to the accumulated
  // μ h |a_z| (and 1e-6 m/s² of solver tolerance) per step.
  double velocity_bound = 0, expected_x = 0, position_bound = 0;
  for (int i = 0; i < sliding_steps; ++i) {
    const Eigen::Vector3d before =
        i == 0 ? Eigen::Vector3d(-speed * kStep, 0, 0.1) : Com(result, *model, i - 1);
    const Eigen::Vector3d a =
        (Com(result, *model, i + 1) - 2.0 * Com(result, *model, i) + before) / (kStep * kStep);
    EXPECT_LT(std::abs(a.z()), 1e-3 * kGravity) << "step " << i;  // Stays on the ground.
    EXPECT_NEAR(a.x(), -mu * (kGravity + a.z()), 1e-6) << "step " << i;
    velocity_bound += kStep * (mu * std::abs(a.z()) + 1e-6);
    const double velocity = speed - (i + 1) * decrement;
    const double measured = (Com(result, *model, i + 1).x() - Com(result, *model, i).x()) / kStep;
    EXPECT_NEAR(measured, velocity, velocity_bound) << "step " << i;
    expected_x += kStep * velocity;
    position_bound += kStep * velocity_bound;
  }
  // The next step sticks (speed left < decrement) and static friction holds the box: it stays
  // where sliding ended, up to its elastic sag.
  const double sag = SagBound(*model);
  for (int i = sliding_steps + 1; i <= steps; ++i)
    EXPECT_NEAR(Com(result, *model, i).x(), expected_x, position_bound + 2.0 * sag)
        << "frame " << i;
  // Sideways, only the asymmetric random modes act, moving points by at most the sag.
  EXPECT_NEAR(Com(result, *model, steps).y(), 0.0, 2.0 * sag);
}

TEST(ForwardSimulator, ZeroDmpKeepsARestingBoxAtRest) {
  const auto model = MakeStiffBox();
  const Environment ground = Ground();
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, ground, Options()).value());
  DmpShape shape;
  shape.num_outputs = 2;
  const Dmp dmp(shape);
  DmpInitOptions init;
  init.beta_scale = 0.0;  // β = 0: D(t) = 0.
  const Eigen::VectorXd p_0 = Pose(*model, {0.3, 0.1, 0.1});
  const auto replay =
      simulator.Run(p_0, p_0, MakeDmpController(dmp, dmp.InitialParameters(init)), 30);
  ASSERT_TRUE(replay.ok()) << replay.status().message();
  ASSERT_TRUE(replay.value().AllConverged()) << replay.value().BriefReport();
  const double sag = SagBound(*model);
  for (int i = 0; i <= 30; ++i)
    EXPECT_LT((Com(replay.value(), *model, i) - p_0.segment<3>(model->layout().c())).norm(), sag)
        << "frame " << i;
  // Same as the passive body.
  const auto passive = simulator.Run(p_0, p_0, MakeZeroController(2), 30);
  ASSERT_TRUE(passive.ok());
  EXPECT_EQ((passive.value().trajectory - replay.value().trajectory).norm(), 0.0);
}

TEST(ForwardSimulator, RejectsBadInput) {
  const auto model = MakeStiffBox();
  const Environment ground = Ground();
  std::string why;
  ASSERT_TRUE(Options().IsValid(&why)) << why;
  EXPECT_FALSE(ForwardSimulationOptions().IsValid(&why)) << "unset scene-level fields must not pass";
  EXPECT_NE(why.find("time_step"), std::string::npos);
  ForwardSimulationOptions options = Options();
  options.friction = 0.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("friction"), std::string::npos);
  options = Options();
  options.time_step = -1;
  EXPECT_FALSE(ForwardSimulator::Create(*model, ground, options).ok());
  options = Options();
  options.contact_distance = -1e-3;
  EXPECT_FALSE(options.IsValid(&why));
  options = Options();
  options.contact_tolerance = 0.5 * options.residual_tolerance;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("contact_tolerance"), std::string::npos);
  options = Options();
  options.max_halvings = -1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("max_halvings"), std::string::npos);
  options = Options();
  options.max_newton_iterations = 0;
  EXPECT_FALSE(options.IsValid(&why));
  options = Options();
  options.residual_tolerance = 0;
  EXPECT_FALSE(options.IsValid(&why));
  options = Options();
  options.contact_regularization = 1e-2;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("contact_regularization"), std::string::npos);
  options = Options();
  options.qcqp.max_iterations = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("qcqp"), std::string::npos);
  SimulationCoupling coupling;
  coupling.contact_candidates = {8};
  EXPECT_FALSE(ForwardSimulator::Create(*model, ground, Options(), coupling).ok());
  coupling = SimulationCoupling();
  coupling.kinetic.vertices = {0, 1};
  coupling.kinetic.weights = Eigen::Vector2d(1.0, 0.0);
  EXPECT_FALSE(ForwardSimulator::Create(*model, ground, Options(), coupling).ok());
  coupling = SimulationCoupling();
  coupling.fixed_coordinates = {3, 2};
  EXPECT_FALSE(ForwardSimulator::Create(*model, ground, Options(), coupling).ok());

  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, ground, Options()).value());
  const Eigen::VectorXd p = Pose(*model, {0, 0, 1});
  EXPECT_FALSE(simulator.Run(p, p.head(3), MakeZeroController(2), 1).ok());
  EXPECT_FALSE(simulator.Run(p, p, MakeZeroController(3), 1).ok());
}

}  // namespace
}  // namespace deformplan
