// The Q- and W-steps of the hybrid optimizer (docs/method.md §5.1–5.2): the control forces in
// closed form, then the DMP controller fitted to them.
#ifndef DEFORMPLAN_SOLVERS_CONTROLLER_STEP_H_
#define DEFORMPLAN_SOLVERS_CONTROLLER_STEP_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/dmp.h"
#include "solvers/lbfgs_minimizer.h"
#include "solvers/period_multistart.h"
#include "solvers/plan_objective.h"

namespace deformplan {

struct ControllerStepOptions {
  DmpInitOptions init;                 // Initial W (phases uniform, α and β small).
  PeriodMultiStartOptions multistart;  // Periodic DMPs: the τ multi-start (§4.3.3).
  LbfgsOptions fit = [] {              // Non-periodic DMPs: L-BFGS iterations per W-step.
    LbfgsOptions few;
    few.max_iterations = 20;
    return few;
  }();
  // Non-periodic DMPs: L-BFGS iterations of the first W-step instead of fit.max_iterations
  // (periodic: multistart.first_step_iterations); ≥ 1.
  int first_fit_iterations = 100;
  // The initial β as a fraction of the body size L, ≥ 0 (0: init.beta_scale as drawn). A
  // static start has zero controls and, in a fluid, zero drag and zero drag gradient: fitted
  // to it, β = 0 and nothing moves (README, "Scenes"). So β_n of output k is drawn as
  // U(−1, 1) · excitation · L · K_kk / (√r d_k) (solvers/modal_scale.h): each neuron alone
  // would hold the body deformed by up to excitation · L (RMS), whatever its size or stiffness.
  double excitation = 0.0;
  // true: the first W-step fits W to the starting trajectory's controls (a start that already
  // moves, e.g. a wave). false: the seed's order (chapter §4.3.3, Algorithm 7): the initial W
  // (phases 2πn/N, random α, β) gives the first P-step its targets D(t_i; W) and is refit only
  // from the second Step on, to controls that the first P-step made non-zero.
  bool fit_start = true;
  // Periodic: replace multistart's min_frequency and frequency_step by a grid of
  // multistart.num_candidates frequencies evenly from 4π / (T h) (two periods in the horizon:
  // a longer period cannot be told from a drift) to the lower of the body's first modal
  // frequency (above it the deformation per unit force falls off as 1/ω²) and π / (2h) (four
  // frames per period, the shortest the trajectory resolves). The seed's
  // fixed grid 0.2 … 5 rad/s fits its bodies; a 10 s horizon with it keeps periods of 24–26 s
  // (measurements, spider probe).
  bool automatic_grid = false;
  // Automatic grid: end at π / (2h) whatever the body's first mode. A swimmer's thrust comes
  // from the drag ∝ (nᵀv)² of its surface, so it grows with stroke speed, and the strokes that
  // swim best can lie above the first mode (README, "Discovering gaits"). A body whose first
  // mode rings slower than two periods per horizon gets this ceiling either way.
  bool grid_to_resolution = false;

  bool IsValid(std::string* why) const;
};

// What a ControllerStep carries from one Step to the next, for checkpoints
// (solvers/hybrid_checkpoint.h). The targets follow from W and are recomputed.
struct ControllerStepState {
  Eigen::VectorXd w;                        // Non-periodic W (empty for a periodic DMP).
  std::vector<PeriodCandidate> candidates;  // Periodic: the τ multi-start's candidates,
  int last_iteration = 0;                   // and its last Step's outer iteration.
  Eigen::MatrixXd controls;                 // r × T: q_i of the last Step.
  bool stepped = false, fitted = false;
};

class ControllerStep {
 public:
  ControllerStep(const PlanProblem& plan, const ControllerStepOptions& options);

  // Q-step then W-step at outer iteration k: a_i is the u-block of frame i's equations
  // without control (at the current P and f_E), q_i = (λ_EOM a_i + λ_DMP D_i)/(λ_EOM + λ_DMP),
  // and W is refit to the q_i. Afterwards targets() holds the new D(t_i; W). With fit_start
  // the first Step takes q_i = a_i (the initial W's D_i are arbitrary, not a controller to
  // stay close to) and fits W with the first-step iteration counts: W starts as the
  // controller of the starting trajectory. Without it the first Step keeps the initial W (no
  // W-step), and the first fit, with those counts, is the second Step's.
  Status Step(int outer_iteration, const Trajectory& frames, const PlanState& state);

  const Dmp& dmp() const { return dmp_; }
  const Eigen::VectorXd& parameters() const;  // The current (best) W.
  const Eigen::MatrixXd& targets() const { return targets_; }    // r × T: D(t_i; W).
  const Eigen::MatrixXd& controls() const { return controls_; }  // r × T: q_i.
  double dmp_cost() const;    // C_DMP = Σ_i |q_i − D(t_i)|² (unweighted).
  int num_candidates() const; // Period candidates alive (1 for non-periodic DMPs).
  double tau() const;         // Current best period τ, s (0 for non-periodic DMPs).

  ControllerStepState SaveState() const;
  // Continues from a saved state; fails, changing nothing, when its sizes or kind (periodic or
  // not) do not match this controller.
  Status RestoreState(const ControllerStepState& state);

 private:
  void UpdateTargets();

  const PlanProblem& plan_;
  ControllerStepOptions options_;
  Dmp dmp_;
  Eigen::VectorXd times_;     // T: t_i = i h.
  Eigen::VectorXd w_;         // Non-periodic W.
  std::unique_ptr<PeriodMultiStart> multistart_;  // Periodic only.
  Eigen::MatrixXd targets_;   // r × T.
  Eigen::MatrixXd controls_;  // r × T.
  bool stepped_ = false;      // Whether a Step has run.
  bool fitted_ = false;       // Whether a W-step has run.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTROLLER_STEP_H_
