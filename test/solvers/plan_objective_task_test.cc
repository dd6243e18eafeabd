// The task terms as PlanObjective wires them (clearance) and the list of terms.
#include "solvers/plan_objective.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "solvers/plan_metrics.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

// The tiny box lifted by `lift` at frame `frame`, resting elsewhere.
Trajectory LiftedAt(const testing_util::TinyContactPlan& scene, int frame, double lift) {
  Trajectory frames = scene.StaticStart();
  frames(scene.model->layout().c() + 2, frame) += lift;
  return frames;
}

PlanState EmptyState(const PlanProblem& plan) {
  PlanState state;
  state.dmp_targets = Eigen::MatrixXd::Zero(plan.model->num_modes(), plan.num_frames);
  return state;
}

TEST(PlanObjective, ClearanceCostsTheShortfallOfEveryCandidate) {
  testing_util::TinyContactPlan scene;
  ClearanceTerm clearance;
  clearance.clearance = 0.05;
  clearance.frames = {5, 6};  // Frame 5 is lifted clear; frames 4 and 7 rest outside the range.
  clearance.weight = 3.0;
  scene.plan.task.com_target.reset();
  scene.plan.task.clearance = clearance;
  for (const double lift : {0.0, 0.02, 0.049, 0.051, 0.2}) {
    Trajectory frames = LiftedAt(scene, 6, lift);
    frames(scene.model->layout().c() + 2, 5) += 2 * clearance.clearance;
    // Independently: each vertex's height above the ground z = 0 in frame 6 (frame 5 adds
    // nothing).
    const Eigen::VectorXd z = scene.model->centred_rest().row(2).transpose().array() +
                              frames(scene.model->layout().c() + 2, 6);
    double expected = 0, shortfall = 0;
    for (int j = 0; j < z.size(); ++j) {
      const double gap = std::max(0.0, clearance.clearance - z[j]);
      expected += clearance.weight * gap * gap;
      shortfall = std::max(shortfall, gap);
    }
    PlanObjective objective(scene.plan, EmptyState(scene.plan), &frames);
    const std::map<PlanTerm, double> costs = objective.TermCosts();
    ASSERT_EQ(costs.count(PlanTerm::kClearance), 1u);
    EXPECT_NEAR(costs.at(PlanTerm::kClearance), expected, 1e-12 * (1 + expected)) << "lift " << lift;

    const std::map<std::string, TaskError> errors =
        ComputePlanMetrics(scene.plan, frames, EmptyState(scene.plan)).task_errors;
    EXPECT_NEAR(errors.at("clearance").value, shortfall, 1e-12) << "lift " << lift;
    EXPECT_NEAR(errors.at("clearance").value, std::max(0.0, clearance.clearance - lift), 1e-12)
        << "the lowest vertex rests at z = 0 before the lift";
  }
}

TEST(PlanObjective, ListsEveryTermOnceInDeclarationOrder) {
  for (size_t k = 0; k < kAllPlanTerms.size(); ++k)
    EXPECT_EQ(static_cast<size_t>(kAllPlanTerms[k]), k) << ToString(kAllPlanTerms[k]);
  EXPECT_EQ(static_cast<size_t>(PlanTerm::kWaypoints) + 1, kAllPlanTerms.size())
      << "kWaypoints is the last enumerator";
  for (size_t a = 0; a < kAllPlanTerms.size(); ++a)
    for (size_t b = a + 1; b < kAllPlanTerms.size(); ++b)
      EXPECT_STRNE(ToString(kAllPlanTerms[a]), ToString(kAllPlanTerms[b]));
}

}  // namespace
}  // namespace deformplan
