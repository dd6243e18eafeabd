// The seed's starts (chapter §4.4): from rest and from random poses the hybrid optimizer must
// have something to work with (issue 11).
#include <gtest/gtest.h>

#include "solvers/hybrid_optimizer.h"
#include "solvers/initial_guess.h"
#include "solvers/plan_metrics.h"
#include "solvers/random_guess.h"
#include "test/testing/box_swimmer_plan.h"

namespace deformplan {
namespace {

using testing_util::SwimmerPlan;

HybridOptions FewIterations(int outer_iterations) {
  HybridOptions options;
  options.outer_iterations = outer_iterations;
  options.lm.max_iterations = 10;
  options.lm.num_threads = 1;
  options.relative_tolerance = 0;  // Run every iteration.
  return options;
}

double MaxModalAmplitude(const PlanProblem& plan, const Trajectory& frames) {
  return frames.topRows(plan.model->num_modes()).cwiseAbs().maxCoeff();
}

// At rest in still water every u-residual, the drag and the drag's Jacobian are zero. With
// the start fitted (the old order) the first W-step sets β = 0 and the run never leaves the
// start; with the seed's order the initial controller bends the body in the first P-step, the
// bending body meets drag, and the centre of mass moves.
TEST(HybridDiscovery, StaticStartIsNotAStationaryPointWithTheSeedsControllerOrder) {
  SwimmerPlan s(-1.0);
  s.plan.planar_normal = Eigen::Vector3d::UnitZ();
  // As scenes/swimmer.json: physics first, so the task cannot simply pull the body along.
  s.plan.eom.eom = 30;
  const Trajectory start = StaticGuess(s.plan);
  const int c = s.plan.model->layout().c();

  HybridOptions fitted = FewIterations(3);
  fitted.controller.fit_start = true;
  const StatusOr<HybridResult> stuck = RunHybridOptimizer(s.plan, fitted, start);
  ASSERT_TRUE(stuck.ok()) << stuck.status().message();
  const double stuck_travel = Travel(s.plan, stuck.value().frames);
  std::cout << "fitted start: max |u_k| " << MaxModalAmplitude(s.plan, stuck.value().frames)
            << ", travel " << stuck_travel << " m\n";
  // The body does not bend (u within 1e-5 of rest); only the task's pull against the rigid
  // residual drags it a few mm.
  EXPECT_LT(MaxModalAmplitude(s.plan, stuck.value().frames), 1e-5);

  HybridOptions seed_order = FewIterations(3);
  seed_order.controller.fit_start = false;
  seed_order.controller.excitation = 0.05;
  const StatusOr<HybridResult> moving = RunHybridOptimizer(s.plan, seed_order, start);
  ASSERT_TRUE(moving.ok()) << moving.status().message();
  const HybridResult& r = moving.value();
  ASSERT_NE(r.status, HybridStatus::kFailed) << r.message;
  const double travel = Travel(s.plan, r.frames);
  std::cout << "max |u_k| " << MaxModalAmplitude(s.plan, r.frames) << ", travel " << travel
            << " m, c_T.x " << r.frames(c, s.plan.num_frames) << " m, tau " << r.tau << " s\n";
  // u leaves rest by 100 times the stuck run's bound, and c travels farther than the task's
  // pull alone moved the fitted run.
  EXPECT_GT(MaxModalAmplitude(s.plan, r.frames), 1e-3);
  EXPECT_GT(travel, 2 * stuck_travel);
}

// Same seed, same run, bit for bit (one thread); another seed, another run.
TEST(HybridDiscovery, RandomStartWithOneSeedIsReproducible) {
  SwimmerPlan s(-1.0);
  s.plan.planar_normal = Eigen::Vector3d::UnitZ();
  auto run = [&](std::uint32_t seed) {
    RandomGuessOptions guess;
    guess.seed = seed;
    HybridOptions options = FewIterations(2);
    options.controller.fit_start = false;
    options.controller.excitation = 0.05;
    options.controller.init.seed = seed;
    StatusOr<HybridResult> result = RunHybridOptimizer(s.plan, options, RandomGuess(s.plan, guess));
    CHECK(result.ok()) << result.status().message();
    return std::move(result).value();
  };
  const HybridResult a = run(5), b = run(5), c = run(6);
  ASSERT_EQ(a.log.size(), b.log.size());
  EXPECT_TRUE((a.frames.array() == b.frames.array()).all());
  EXPECT_TRUE((a.dmp_parameters.array() == b.dmp_parameters.array()).all());
  EXPECT_EQ(a.log.back().total_cost, b.log.back().total_cost);
  EXPECT_GT((a.frames - c.frames).norm(), 0.0);
}


// The λ_EOM ramp is logged on its iterations, and convergence waits for the full λ_EOM: with
// a tolerance that any run whose cost does not rise meets at once (1), the run stops
// only after the ramp plus the patience window.
TEST(HybridDiscovery, ContinuationRampsLambdaEomBeforeConvergenceIsTested) {
  SwimmerPlan s(-1.0);
  s.plan.planar_normal = Eigen::Vector3d::UnitZ();
  HybridOptions options = FewIterations(10);
  options.relative_tolerance = 1.0;
  options.patience = 1;
  options.continuation_factor = 0.01;
  options.continuation_iterations = 3;
  const StatusOr<HybridResult> result = RunHybridOptimizer(s.plan, options, StaticGuess(s.plan));
  ASSERT_TRUE(result.ok()) << result.status().message();
  const HybridResult& r = result.value();
  EXPECT_EQ(r.status, HybridStatus::kConverged);
  ASSERT_EQ(r.log.size(), 5u);  // 3 ramp iterations, then 1 + patience at full λ_EOM.
  EXPECT_NE(r.log[0].event.find("continuation: lambda_EOM x 0.01"), std::string::npos)
      << r.log[0].event;
  for (int k = 0; k < 3; ++k)
    EXPECT_NE(r.log[k].event.find("continuation"), std::string::npos) << k;
  for (int k = 3; k < 5; ++k)
    EXPECT_EQ(r.log[k].event.find("continuation"), std::string::npos) << k;
}

TEST(HybridOptions, RejectsAContinuationFactorOutsideZeroToOne) {
  HybridOptions options = FewIterations(1);
  std::string why;
  ASSERT_TRUE(options.IsValid(&why)) << why;
  options.continuation_factor = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("continuation_factor"), std::string::npos) << why;
  options.continuation_factor = 1.5;
  EXPECT_FALSE(options.IsValid(&why));
  options.continuation_factor = 1;
  options.continuation_iterations = -1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("continuation_iterations"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
