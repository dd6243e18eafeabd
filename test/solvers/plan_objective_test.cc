// The self-collision and regularizer terms as PlanObjective wires them: which pairs enter,
// what they cost (against costs computed here from the pairs and the trajectory), their
// Jacobians in place, and that LM lowers them.
#include "solvers/plan_objective.h"

#include <gtest/gtest.h>

#include "residuals/self_collision_residual.h"
#include "solvers/levenberg_marquardt.h"
#include "test/testing/cost_function_checker.h"
#include "test/testing/folding_strip.h"

namespace deformplan {
namespace {

constexpr double kGap = 0.01;     // Fold gap at u = 1, m.
constexpr double kMargin = 0.02;  // δ > kGap: the folded halves are inside each other's margin.

// The folding strip (test/testing/folding_strip.h) as a 3-frame plan without environment.
struct FoldingStrip {
  testing_util::FoldingStrip body = testing_util::MakeFoldingStrip(kGap);
  const LinearModalModel* model = body.model.get();
  PlanProblem plan;

  FoldingStrip() {
    const int v = model->num_vertices();
    plan.model = model;
    plan.num_frames = 3;
    plan.time_step = 0.05;
    plan.contact_set = {0.01, 0.01};
    plan.gravity.setZero();
    plan.body_size = 0.85;
    for (int j = 0; j < v; ++j) plan.eom.kinetic_vertices.push_back(j);
    plan.eom.kinetic_weights = Eigen::VectorXd::Ones(v);
    plan.eom.force_scale = model->total_mass();
    plan.weights.self_collision = 1e3;
    plan.collision_margin = kMargin;
    plan.surface_triangles = body.surface;
    plan.dmp.kind = DmpKind::kNonPeriodic;
    plan.dmp.num_neurons = 2;
    plan.dmp.num_outputs = 1;
    plan.dmp.t_end = plan.t_end();
  }

  // Every frame (p_0 included, so the body starts there at rest) at deformation u.
  Trajectory Held(double u) {
    plan.initial = Eigen::VectorXd::Zero(model->dof());
    plan.initial[0] = u;
    return plan.initial.replicate(1, plan.num_frames + 1);
  }

  PlanState State() const {
    PlanState state;
    state.dmp_targets = Eigen::MatrixXd::Zero(1, plan.num_frames);
    state.contacts.assign(plan.num_frames, {});
    return state;
  }
};

// Σ over frames 1..T and pairs of λ max(0, δ − d)², with d measured from the pairs' points.
double ExpectedSelfCollisionCost(const FoldingStrip& strip, const Trajectory& frames,
                                 const PlanState& state) {
  double cost = 0;
  for (int i = 1; i <= strip.plan.num_frames; ++i) {
    for (const SelfContactPair& pair : state.self_contacts[i]) {
      VertexEvaluation eval;
      const std::vector<int> vertices = {pair.vertex, pair.corners[0], pair.corners[1],
                                         pair.corners[2]};
      strip.model->EvaluateVertices(frames.col(i), vertices, Derivatives::kNone, &eval);
      const Eigen::Vector3d closest = eval.positions.rightCols<3>() * pair.barycentric;
      const double gap = std::max(0.0, kMargin - (eval.positions.col(0) - closest).norm());
      cost += strip.plan.weights.self_collision * gap * gap;
    }
  }
  return cost;
}

TEST(PlanObjectiveSelfCollision, RestingStripHasNoPairsAndNoTerm) {
  FoldingStrip strip;
  Trajectory frames = strip.Held(0.0);
  const std::unique_ptr<SelfContactSet> finder = MakeSelfContactSet(strip.plan);
  ASSERT_NE(finder, nullptr);
  EXPECT_EQ(finder->Update(frames), 0);
  PlanState state = strip.State();
  state.self_contacts = finder->all_pairs();
  PlanObjective objective(strip.plan, state, &frames);
  EXPECT_EQ(objective.TermCosts().count(PlanTerm::kSelfCollision), 0u);
}

TEST(PlanObjectiveSelfCollision, NoFinderWithoutWeightMarginOrSurface) {
  FoldingStrip strip;
  strip.plan.weights.self_collision = 0;
  EXPECT_EQ(MakeSelfContactSet(strip.plan), nullptr);
  strip.plan.weights.self_collision = 1;
  strip.plan.collision_margin = 0;
  EXPECT_EQ(MakeSelfContactSet(strip.plan), nullptr);
  strip.plan.collision_margin = kMargin;
  strip.plan.surface_triangles.resize(3, 0);
  EXPECT_EQ(MakeSelfContactSet(strip.plan), nullptr);
}

TEST(PlanObjectiveSelfCollision, FoldedStripPaysAndLevenbergMarquardtOpensTheFold) {
  FoldingStrip strip;
  Trajectory frames = strip.Held(1.0);
  std::string why;
  ASSERT_TRUE(strip.plan.IsValid(&why)) << why;
  const std::unique_ptr<SelfContactSet> finder = MakeSelfContactSet(strip.plan);
  ASSERT_NE(finder, nullptr);
  const int num_pairs = finder->Update(frames);
  PlanState state = strip.State();
  state.self_contacts = finder->all_pairs();
  ASSERT_GT(num_pairs, 0);
  EXPECT_TRUE(state.self_contacts[0].empty());
  for (int i = 1; i <= strip.plan.num_frames; ++i) {
    // The same pairs in every (identical) frame, each within the search radius 2δ.
    EXPECT_EQ(state.self_contacts[i].size(), state.self_contacts[1].size());
    for (const SelfContactPair& pair : state.self_contacts[i])
      EXPECT_LE(pair.distance, 2 * kMargin);
  }

  PlanObjective objective(strip.plan, state, &frames);
  const double before = objective.TermCosts().at(PlanTerm::kSelfCollision);
  const double expected = ExpectedSelfCollisionCost(strip, frames, state);
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(before, expected, 1e-9 * expected);

  // The wired residuals' Jacobians at frame 1, for the pairs that the fold mode moves apart:
  // pairs within the unmoved half have a zero Jacobian by construction, where central
  // differences see only rounding. Which pairs the mode moves is decided from residuals alone,
  // and pairs at the hinge's kink (d ≈ δ) are left out.
  std::vector<ceres::ResidualBlockId> blocks;
  objective.problem()->GetResidualBlocksForParameterBlock(frames.col(1).data(), &blocks);
  int checked = 0;
  for (ceres::ResidualBlockId id : blocks) {
    const ceres::CostFunction* cost = objective.problem()->GetCostFunctionForResidualBlock(id);
    if (dynamic_cast<const SelfCollisionResidual*>(cost) == nullptr) continue;
    Eigen::VectorXd at, opened, closed;
    Eigen::VectorXd p = frames.col(1);
    ASSERT_TRUE(testing_util::EvaluateCost(*cost, {p}, &at, nullptr));
    p[0] -= 1e-4;
    ASSERT_TRUE(testing_util::EvaluateCost(*cost, {p}, &opened, nullptr));
    p[0] += 2e-4;
    ASSERT_TRUE(testing_util::EvaluateCost(*cost, {p}, &closed, nullptr));
    const double sqrt_weight = std::sqrt(strip.plan.weights.self_collision);
    if (std::min({at[0], opened[0], closed[0]}) <= 0 ||
        std::abs(closed[0] - opened[0]) < 1e-8 * sqrt_weight)
      continue;
    testing_util::ExpectJacobiansMatchFiniteDifferences(*cost, {frames.col(1)});
    ++checked;
  }
  EXPECT_GT(checked, 0);

  LevenbergMarquardtOptions lm;
  lm.max_iterations = 20;
  ASSERT_TRUE(SolveLevenbergMarquardt(lm, objective.problem()).ok());
  const double after = objective.TermCosts().at(PlanTerm::kSelfCollision);
  std::cout << "self-collision cost " << before << " -> " << after << " over " << num_pairs
            << " pairs (" << checked << " Jacobians checked); u at frame 1: " << frames(0, 1)
            << "\n";
  EXPECT_LT(after, 0.1 * before);
  // It opened the fold rather than pushing through it: u fell below 1 in every frame.
  for (int i = 1; i <= strip.plan.num_frames; ++i) EXPECT_LT(frames(0, i), 1.0) << "frame " << i;
}

TEST(PlanObjectiveRegularizers, CostsMatchTheirFormulasAndAreAbsentWhenOff) {
  FoldingStrip strip;
  strip.plan.weights.self_collision = 0;
  Trajectory frames = strip.Held(0.0);
  const Eigen::RowVectorXd u = (Eigen::RowVectorXd(4) << 0.0, 0.3, -0.2, 0.5).finished();
  frames.row(0) = u;
  frames.row(1).setConstant(0.7);  // Rigid motion the regularizers must ignore.
  {
    PlanObjective off(strip.plan, strip.State(), &frames);
    EXPECT_EQ(off.TermCosts().count(PlanTerm::kModalAmplitude), 0u);
    EXPECT_EQ(off.TermCosts().count(PlanTerm::kModalVelocity), 0u);
  }
  strip.plan.regularizers.modal_amplitude = 2.0;
  strip.plan.regularizers.modal_velocity = 0.5;
  PlanObjective objective(strip.plan, strip.State(), &frames);
  const std::map<PlanTerm, double> costs = objective.TermCosts();
  // Frames 1..3, in units of s² = M L²: 2 (0.09 + 0.04 + 0.25); 0.5 (0.09 + 0.25 + 0.49) / 0.05².
  const double s2 = strip.model->total_mass() * strip.plan.body_size * strip.plan.body_size;
  EXPECT_NEAR(costs.at(PlanTerm::kModalAmplitude), 2.0 * 0.38 / s2, 1e-12);
  EXPECT_NEAR(costs.at(PlanTerm::kModalVelocity), 0.5 * 0.83 / 0.0025 / s2, 1e-9);
  EXPECT_STREQ(ToString(PlanTerm::kModalAmplitude), "modal_amplitude");
  EXPECT_STREQ(ToString(PlanTerm::kModalVelocity), "modal_velocity");
  EXPECT_STREQ(ToString(PlanTerm::kSelfCollision), "self_collision");
}

}  // namespace
}  // namespace deformplan
