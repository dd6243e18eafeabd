#include "solvers/wave_guess.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/world/fluid_drag.h"
#include "residuals/eom_residual.h"
#include "test/testing/box_swimmer_plan.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

using testing_util::AllVertices;
using testing_util::SwimmerPlan;

// |g|∞ over the in-plane rigid rows (x, y force, z torque) of every frame's equations of
// motion (no control), N or N m.
double MaxRigidForce(const PlanProblem& plan, const Trajectory& frames) {
  const int r = plan.model->num_modes();
  EomFrameData data;
  data.time_step = plan.time_step;
  data.dmp_target = Eigen::VectorXd::Zero(r);
  data.external_force = plan.external_force;
  double worst = 0;
  for (int i = 0; i < plan.num_frames; ++i) {
    const EomResidual eom(*plan.model, plan.eom, data, i == 0);
    const Eigen::VectorXd before = frames.col(std::max(i - 1, 0));
    const double* blocks[3] = {frames.col(i + 1).data(), frames.col(i).data(), before.data()};
    const Eigen::VectorXd g = eom.Force(blocks);
    for (const int row : {r, r + 1, r + 5}) worst = std::max(worst, std::abs(g(row)));
  }
  return worst;
}

TEST(WaveGuess, SwimmingFrameIsTheLongAxisTowardTheTarget) {
  SwimmerPlan toward_minus(-1.0);
  const SwimmingFrame frame = ComputeSwimmingFrame(toward_minus.plan, Eigen::Vector3d(-1, 0, 0));
  EXPECT_NEAR(frame.axis.x(), -1.0, 1e-9);
  EXPECT_NEAR(frame.length, 0.6, 1e-12);
  EXPECT_NEAR(std::abs(frame.lateral.z()), 1.0, 1e-9);  // Thinnest extent: 0.08 m along z.
  toward_minus.plan.planar_normal = Eigen::Vector3d::UnitZ();
  const SwimmingFrame planar = ComputeSwimmingFrame(toward_minus.plan, Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(planar.axis.x(), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(planar.lateral.y()), 1.0, 1e-9);  // In the plane.
}

TEST(WaveGuess, RigidMotionSolvesTheEquationsAndSwimsHeadFirst) {
  for (const double target_x : {1.0, -1.0}) {
    SwimmerPlan s(target_x);
    s.plan.planar_normal = Eigen::Vector3d::UnitZ();
    const StatusOr<Trajectory> guess = WaveGuess(s.plan, WaveGuessOptions());
    ASSERT_TRUE(guess.ok()) << guess.status().message();
    const Trajectory& frames = guess.value();
    ASSERT_EQ(frames.rows(), s.plan.dof());
    ASSERT_EQ(frames.cols(), s.plan.num_frames + 1);
    EXPECT_EQ(frames.col(0), s.plan.initial);
    EXPECT_LE(MaxRigidForce(s.plan, frames), WaveGuessOptions().residual_tolerance * s.plan.eom.force_scale);
    // Out of plane: z translation, x and y rotation untouched.
    for (const int k : OutOfPlaneCoordinates(s.swimmer.model->layout(), Eigen::Vector3d::UnitZ()))
      EXPECT_EQ(frames.row(k).cwiseAbs().maxCoeff(), 0.0) << "coordinate " << k;
    // The body bends and is pushed head first, toward the target.
    const int c = s.swimmer.model->layout().c();
    EXPECT_GT(frames.col(s.plan.num_frames).head(6).norm(), 0.0);
    const double travelled = frames(c, s.plan.num_frames) * target_x;
    EXPECT_GT(travelled, 0.01) << "target x " << target_x;
    LOG(INFO) << "target " << target_x << ": COM x " << frames(c, s.plan.num_frames)
              << " m after 2 s, yaw " << frames(c + 5, s.plan.num_frames);
  }
}

TEST(WaveGuess, TheWaveTravelsFromHeadToTail) {
  SwimmerPlan s(1.0);
  s.plan.planar_normal = Eigen::Vector3d::UnitZ();
  const StatusOr<Trajectory> guess = WaveGuess(s.plan, WaveGuessOptions());
  ASSERT_TRUE(guess.ok()) << guess.status().message();
  // Lateral (y) displacement, in the body frame, of the vertex stations at s = 0.2, 0.5 and
  // 0.8 of the length from the head (x = 0.18, 0, −0.18), whose prescribed phases −2πs are
  // 0.6π apart.
  const ReducedModel& model = *s.swimmer.model;
  const std::vector<int> all = AllVertices(model);
  VertexEvaluation rest;
  model.EvaluateVertices(s.plan.initial, all, Derivatives::kNone, &rest);
  const auto lateral_at = [&](const Eigen::VectorXd& p, double x) {
    Eigen::VectorXd deformed_only = s.plan.initial;
    deformed_only.head(model.num_modes()) = p.head(model.num_modes());
    VertexEvaluation shape;
    model.EvaluateVertices(deformed_only, all, Derivatives::kNone, &shape);
    double sum = 0;
    int count = 0;
    for (int k = 0; k < model.num_vertices(); ++k)
      if (std::abs(rest.positions(0, k) - x) < 1e-6) {
        sum += shape.positions(1, k) - rest.positions(1, k);
        ++count;
      }
    return sum / count;
  };
  // Phase of each station from its correlation with sin and cos of ωt over frames 20..39
  // (one period at 2 Hz is 10 frames: two periods).
  const double omega = 2 * M_PI * 2.0;
  const auto phase = [&](double x) {
    double s_sum = 0, c_sum = 0;
    for (int i = 20; i < 40; ++i) {
      const double t = i * 0.05, y = lateral_at(guess.value().col(i), x);
      s_sum += y * std::sin(omega * t);
      c_sum += y * std::cos(omega * t);
    }
    return std::atan2(c_sum, s_sum);  // y ∝ sin(ωt + phase).
  };
  const double head = phase(0.18), middle = phase(0.0), tail = phase(-0.18);
  // Travelling head → tail: the phase falls along the body (wrapped to (−π, π]).
  const auto lag = [](double a, double b) { return std::remainder(a - b, 2 * M_PI); };
  EXPECT_GT(lag(head, middle), 0.5) << "head " << head << " middle " << middle;
  EXPECT_GT(lag(middle, tail), 0.5) << "middle " << middle << " tail " << tail;
}

TEST(WaveGuess, ErrorsNameTheProblem) {
  SwimmerPlan s(1.0);
  WaveGuessOptions options;
  options.frequency = 0;
  StatusOr<Trajectory> guess = WaveGuess(s.plan, options);
  ASSERT_FALSE(guess.ok());
  EXPECT_NE(guess.status().message().find("frequency = 0"), std::string::npos);
  s.plan.external_force = nullptr;
  guess = WaveGuess(s.plan, WaveGuessOptions());
  ASSERT_FALSE(guess.ok());
  EXPECT_NE(guess.status().message().find("fluid"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
