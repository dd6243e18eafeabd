#include "solvers/joint_plan_function.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "solvers/plan_metrics.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

using testing_util::TinyContactPlan;

// Every frame's members: the candidates within 1 cm of the ground at the initial pose, with
// the ground's cone frame.
JointContacts BottomContacts(const PlanProblem& plan) {
  VertexEvaluation eval;
  plan.model->EvaluateVertices(plan.initial, plan.contact_candidates, Derivatives::kNone, &eval);
  JointContacts contacts;
  contacts.members.resize(plan.num_frames);
  contacts.frames.resize(plan.num_frames);
  for (int i = 0; i < plan.num_frames; ++i)
    for (int c = 0; c < eval.positions.cols(); ++c)
      if (eval.positions(2, c) < 0.01) {
        contacts.members[i].push_back(c);
        contacts.frames[i].push_back(MakeContactFrame(Eigen::Vector3d::UnitZ(), plan.friction));
      }
  return contacts;
}

// A generic point: frames near the rest pose, loaded contacts, a random controller.
Eigen::VectorXd RandomPoint(const PlanProblem& plan, const JointPlanFunction& function,
                            std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Trajectory frames = plan.initial.replicate(1, plan.num_frames + 1);
  frames.rightCols(plan.num_frames) += Eigen::MatrixXd::NullaryExpr(
      plan.dof(), plan.num_frames, [&] { return 0.02 * uniform(rng); });
  ForceParameters theta(plan.num_frames);
  for (int i = 0; i < plan.num_frames; ++i) {
    theta[i].resize(3, function.contacts().members[i].size());
    for (int k = 0; k < theta[i].cols(); ++k)
      theta[i].col(k) = Eigen::Vector3d(1.5 + 0.5 * uniform(rng), uniform(rng), uniform(rng));
  }
  DmpInitOptions init;
  init.beta_scale =
      50.0;  // D of the order of the weight F_ref, so that ∂C/∂W stands out of FD noise.
  init.seed = seed;
  return function.Pack(frames, theta, function.dmp().InitialParameters(init));
}

// Central differences of the cost (the value path only) against the analytic gradient, per
// variable group (P, θ, W: their gradients differ by orders of magnitude): every entry within
// 1e-6 of its group's largest entry.
void ExpectGradientMatchesCentralDifferences(const PlanProblem& plan,
                                             const JointPlanFunction& function,
                                             const Eigen::VectorXd& x) {
  Eigen::VectorXd analytic(x.size());
  double cost = 0;
  ASSERT_TRUE(function.Evaluate(x.data(), &cost, analytic.data()));
  Eigen::VectorXd numeric(x.size());
  for (int k = 0; k < x.size(); ++k) {
    const double step = 1e-6 * std::max(1.0, std::abs(x[k]));
    Eigen::VectorXd plus = x, minus = x;
    plus[k] += step;
    minus[k] -= step;
    double cost_plus = 0, cost_minus = 0;
    ASSERT_TRUE(function.Evaluate(plus.data(), &cost_plus, nullptr));
    ASSERT_TRUE(function.Evaluate(minus.data(), &cost_minus, nullptr));
    numeric[k] = (cost_plus - cost_minus) / (2 * step);
  }
  const int frames_end = plan.num_frames * plan.dof();
  const int w_begin = function.NumParameters() - function.dmp().num_parameters();
  const struct {
    const char* name;
    int begin, end;
  } groups[] = {{"P", 0, frames_end},
                {"theta", frames_end, w_begin},
                {"W", w_begin, static_cast<int>(x.size())}};
  for (const auto& group : groups) {
    const int size = group.end - group.begin;
    ASSERT_GT(size, 0) << group.name;
    const Eigen::VectorXd a = analytic.segment(group.begin, size);
    const double scale = a.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0) << group.name;
    Eigen::Index worst = 0;
    const double error = (a - numeric.segment(group.begin, size)).cwiseAbs().maxCoeff(&worst);
    EXPECT_LT(error, 1e-6 * scale)
        << group.name << " entry " << worst << " of " << size << ", largest entry " << scale;
  }
}

TEST(JointPlanFunction, CostIsThePlanObjectiveOfTheUnpackedState) {
  TinyContactPlan scene;
  const JointPlanFunction function(scene.plan, BottomContacts(scene.plan));
  const Eigen::VectorXd x = RandomPoint(scene.plan, function, 1);
  double cost = 0;
  ASSERT_TRUE(function.Evaluate(x.data(), &cost, nullptr));
  Trajectory frames = function.Frames(x.data());
  EXPECT_EQ(frames.col(0), scene.plan.initial);
  PlanObjective objective(scene.plan, function.State(x.data()), &frames);
  EXPECT_NEAR(cost, objective.TotalCost(), 1e-12 * cost);
  EXPECT_GT(function.DmpCost(x.data()), 0.0);
}

TEST(JointPlanFunction, ForcesAreInsideTheirConesByConstruction) {
  TinyContactPlan scene;
  const JointPlanFunction function(scene.plan, BottomContacts(scene.plan));
  const Eigen::VectorXd x = RandomPoint(scene.plan, function, 2);
  const PlanState state = function.State(x.data());
  EXPECT_GT(state.forces[0].colwise().norm().maxCoeff(), 0.0);
  EXPECT_LE(ComputePlanMetrics(scene.plan, function.Frames(x.data()), state).max_cone_violation,
            0.0);
}

TEST(JointPlanFunction, PackAndUnpackAreInverse) {
  TinyContactPlan scene;
  const JointPlanFunction function(scene.plan, BottomContacts(scene.plan));
  const Eigen::VectorXd x = RandomPoint(scene.plan, function, 3);
  EXPECT_EQ(function.Pack(function.Frames(x.data()), function.Theta(x.data()),
                          function.DmpParameters(x.data())),
            x);
}

TEST(JointPlanFunction, GradientMatchesCentralDifferences) {
  TinyContactPlan scene;
  const JointPlanFunction function(scene.plan, BottomContacts(scene.plan));
  ExpectGradientMatchesCentralDifferences(scene.plan, function,
                                          RandomPoint(scene.plan, function, 4));
}

TEST(JointPlanFunction, PeriodicControllerGradientMatchesCentralDifferences) {
  TinyContactPlan scene;
  scene.plan.dmp.kind = DmpKind::kPeriodic;
  const JointPlanFunction function(scene.plan, BottomContacts(scene.plan));
  ExpectGradientMatchesCentralDifferences(scene.plan, function,
                                          RandomPoint(scene.plan, function, 5));
}

// Planar mode: the out-of-plane coordinates (c_y, w_x, w_z for the normal y) get no gradient.
TEST(JointPlanFunction, PlanarGradientIsZeroOutOfPlaneAndMatchesInPlane) {
  TinyContactPlan scene;
  scene.plan.planar_normal = Eigen::Vector3d::UnitY();
  const JointPlanFunction function(scene.plan, BottomContacts(scene.plan));
  Eigen::VectorXd x = RandomPoint(scene.plan, function, 6);
  Eigen::VectorXd gradient(x.size());
  double cost = 0;
  ASSERT_TRUE(function.Evaluate(x.data(), &cost, gradient.data()));
  const FrameLayout layout = scene.model->layout();
  for (int i = 0; i < scene.plan.num_frames; ++i)
    for (int fixed : {layout.c() + 1, layout.w(), layout.w() + 2})
      EXPECT_EQ(gradient[i * scene.plan.dof() + fixed], 0.0) << "frame " << i + 1;
  // The in-plane entries are the full gradient's: compare with the non-planar function.
  scene.plan.planar_normal.reset();
  const JointPlanFunction full(scene.plan, BottomContacts(scene.plan));
  Eigen::VectorXd full_gradient(x.size());
  ASSERT_TRUE(full.Evaluate(x.data(), &cost, full_gradient.data()));
  for (int i = 0; i < scene.plan.num_frames; ++i)
    for (int fixed : {layout.c() + 1, layout.w(), layout.w() + 2})
      full_gradient[i * scene.plan.dof() + fixed] = 0.0;
  EXPECT_LT((gradient - full_gradient).cwiseAbs().maxCoeff(),
            1e-12 * full_gradient.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace deformplan
