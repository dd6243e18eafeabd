// A seeded multi-start around the hybrid optimizer [deformplan; the chapter notes that contact-
// rich animations can end in bad local minima, §4.4, Fig. 4.7]. K runs differ only in their
// seed, initial.seed + k, which draws the DMP's initial α, β (and, for the random start, the
// start's poses); each runs a few outer iterations, the one with the lowest total cost C is
// kept and continued from its trajectory for the rest of the outer iterations. Nothing in it
// knows the task: it is the same for a jump, a walk or a swim.
#ifndef DEFORMPLAN_SOLVERS_SEEDED_MULTISTART_H_
#define DEFORMPLAN_SOLVERS_SEEDED_MULTISTART_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "solvers/hybrid_optimizer.h"

namespace deformplan {

// solver.starts and solver.start_iterations (scene schema: defaults and ranges).
struct SeededMultiStartOptions {
  int starts = 1;            // K ≥ 1; 1 runs the hybrid optimizer once, as without this.
  int probe_iterations = 5;  // ≥ 1 outer iterations per start before the choice.
  // Periodic DMP: start k also begins at the period grid's position k / (K − 1)
  // (PeriodMultiStartOptions::initial_position), so that the starts try K first periods.
  bool spread_periods = false;

  bool IsValid(std::string* why) const;
};

struct SeededMultiStartResult {
  HybridResult result;            // The kept start's probe and continuation, one log.
  std::vector<double> probe_costs;  // Total cost C of each start after its probe.
  int kept = 0;                   // Index k of the kept start (seed = base seed + k).
  Trajectory start;               // The kept start's starting trajectory.
};

// The starting trajectory for one seed (the scene's initial.guess drawn with that seed).
using SeededStart = std::function<StatusOr<Trajectory>(std::uint32_t seed)>;

// With K = 1 this is RunHybridOptimizer(plan, options, make_start(seed)). Otherwise every start
// k runs min(probe_iterations, outer_iterations) outer iterations with controller seed
// seed + k; the lowest C wins (ties: the lowest k) and is continued for the remaining outer
// iterations with its controller fitted to its trajectory (fit_start, no λ_EOM ramp: the
// probe ran it). A failed start fails the run. The log's iterations are numbered on, and the
// continuation's first entry says which start was kept. wall_seconds counts every start.
// With K > 1 options.checkpoint is never called, and options.resume is an error.
StatusOr<SeededMultiStartResult> RunSeededMultiStart(
    const PlanProblem& plan, const HybridOptions& options,
    const SeededMultiStartOptions& multistart, std::uint32_t seed, const SeededStart& make_start,
    const std::function<void(const OuterIterationLog&)>& progress = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_SEEDED_MULTISTART_H_
