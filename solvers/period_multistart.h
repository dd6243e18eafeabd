// The multi-start on the DMP period τ (§4.3.3, docs/method.md §5.2): C_DMP has bad local minima
// in τ near any single initial guess, so the W-step keeps several candidate controllers that
// start from the periods 2π/τ = 0.2, 0.4, …, 5 rad/s, and uses the one with the smallest C_DMP.
#ifndef DEFORMPLAN_SOLVERS_PERIOD_MULTISTART_H_
#define DEFORMPLAN_SOLVERS_PERIOD_MULTISTART_H_

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/dmp.h"
#include "core/base/status.h"
#include "solvers/lbfgs_minimizer.h"

namespace deformplan {

struct PeriodMultiStartOptions {
  double min_frequency = 0.2;   // 2π/τ of the first candidate, rad/s; > 0.
  double frequency_step = 0.2;  // Grid spacing of 2π/τ, rad/s; > 0.
  int num_candidates = 25;      // ≥ 1; with the defaults the grid is 0.2, 0.4, …, 5.0.
  int restart_interval = 10;  // ≥ 1; every candidate runs at outer iterations k ≡ 0 (mod this).
  int prune_window = 100;     // ≥ 1; drop a candidate not chosen best for this many iterations.
  double merge_tolerance = 1e-3;  // ≥ 0; merge candidates whose τ differ by ≤ this, relatively.
  // L-BFGS per candidate per run: a few iterations, since the targets change every iteration.
  LbfgsOptions lbfgs = [] {
    LbfgsOptions few;
    few.max_iterations = 5;
    return few;
  }();
  // L-BFGS iterations per candidate at the first Step instead of lbfgs.max_iterations: that
  // step fits the starting trajectory's controls from the arbitrary initial W, so a few
  // iterations would leave the first P-step fighting a controller that fits nothing; ≥ 1.
  int first_step_iterations = 100;
  // Which grid candidate is best() before the first Step, i.e. whose τ drives the first P-step
  // of a start without fit_start: the one nearest initial_position · (num_candidates − 1), in
  // [0, 1]. 0 is the first (the longest period). Without it every static start bends the body
  // at that one period, and the W-steps, which choose the candidate that best fits the controls,
  // find that period again (README, "Discovering gaits": τ stuck at the grid's first candidate).
  double initial_position = 0.0;

  // False, with the offending field and value in *why, if a field is out of range.
  bool IsValid(std::string* why) const;
};

// One candidate controller.
struct PeriodCandidate {
  Eigen::VectorXd w;                                      // Its DMP parameters (Dmp layout).
  double cost = std::numeric_limits<double>::infinity();  // C_DMP after its last run.
  // The last outer iteration at which it was chosen best. The first Step counts as a choice
  // of every candidate, so each gets a full prune window to prove itself.
  int last_chosen = 0;
};

// Candidates whose periods agree within relative_tolerance have converged to the same local
// minimum: |τ_a − τ_b| ≤ relative_tolerance · max(τ_a, τ_b).
bool ShouldMerge(double tau_a, double tau_b, double relative_tolerance);

// A candidate not chosen best during the last prune_window outer iterations is dropped:
// outer_iteration − last_chosen ≥ prune_window.
bool ShouldPrune(const PeriodCandidate& candidate, int outer_iteration, int prune_window);

// The W-step with the period multi-start, driven by the caller's outer iteration counter.
class PeriodMultiStart {
 public:
  // One candidate per grid frequency, each a copy of initial_w (α, μ, β) with its own τ; the
  // candidate at initial_position first.
  // CHECKs that the DMP is periodic, the options are valid and initial_w has the DMP's size.
  PeriodMultiStart(const Dmp& dmp, const PeriodMultiStartOptions& options,
                   const Eigen::VectorXd& initial_w);

  // The W-step at outer iteration `outer_iteration` (strictly increasing across calls) for the
  // targets q_i (T × r) at `times` (T). At a restart (the first Step, and every multiple of
  // restart_interval) every candidate runs, then the best is chosen, merged duplicates removed
  // and stale candidates pruned; at other iterations only the best runs. Fails on malformed
  // targets.
  Status Step(int outer_iteration, const Eigen::MatrixXd& targets, const Eigen::VectorXd& times);

  // The best candidate's W and C_DMP (before the first Step: the first grid candidate, cost ∞).
  const Eigen::VectorXd& best() const { return candidates_.front().w; }
  double best_cost() const { return candidates_.front().cost; }
  int num_candidates() const { return static_cast<int>(candidates_.size()); }
  // Best first; the others in the cost order of the last restart.
  const std::vector<PeriodCandidate>& candidates() const { return candidates_; }
  // The outer iteration of the last Step (INT_MIN before the first).
  int last_iteration() const { return last_iteration_; }

  // Replaces the candidates and the last Step's iteration by a checkpoint's
  // (solvers/hybrid_checkpoint.h); fails, changing nothing, on an empty list or a W of the
  // wrong size.
  Status Restore(const std::vector<PeriodCandidate>& candidates, int last_iteration);

 private:
  Status Run(const Eigen::MatrixXd& targets, const Eigen::VectorXd& times, int iterations,
             PeriodCandidate* candidate) const;
  // Sorts by cost, marks the front as chosen at outer_iteration.
  void ChooseBest(int outer_iteration);
  void MergeDuplicates();
  void PruneStale(int outer_iteration);

  Dmp dmp_;
  PeriodMultiStartOptions options_;
  std::vector<PeriodCandidate> candidates_;
  int last_iteration_ = std::numeric_limits<int>::min();
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PERIOD_MULTISTART_H_
