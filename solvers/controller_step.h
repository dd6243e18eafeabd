// The Q- and W-steps of the hybrid optimizer (docs/method.md §5.1–5.2): the control forces in
// closed form, then the DMP controller fitted to them.
#ifndef DEFORMPLAN_SOLVERS_CONTROLLER_STEP_H_
#define DEFORMPLAN_SOLVERS_CONTROLLER_STEP_H_

#include <memory>
#include <string>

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

  bool IsValid(std::string* why) const;
};

class ControllerStep {
 public:
  ControllerStep(const PlanProblem& plan, const ControllerStepOptions& options);

  // Q-step then W-step at outer iteration k: a_i is the u-block of frame i's equations
  // without control (at the current P and f_E), q_i = (λ_EOM a_i + λ_DMP D_i)/(λ_EOM + λ_DMP),
  // and W is refit to the q_i. Afterwards targets() holds the new D(t_i; W). The first Step
  // takes q_i = a_i (the initial W's D_i are arbitrary, not a controller to stay close to)
  // and fits W with the first-step iteration counts: W starts as the controller of the
  // starting trajectory.
  Status Step(int outer_iteration, const Trajectory& frames, const PlanState& state);

  const Dmp& dmp() const { return dmp_; }
  const Eigen::VectorXd& parameters() const;  // The current (best) W.
  const Eigen::MatrixXd& targets() const { return targets_; }    // r × T: D(t_i; W).
  const Eigen::MatrixXd& controls() const { return controls_; }  // r × T: q_i.
  double dmp_cost() const;    // C_DMP = Σ_i |q_i − D(t_i)|² (unweighted).
  int num_candidates() const; // Period candidates alive (1 for non-periodic DMPs).
  double tau() const;         // Current best period τ, s (0 for non-periodic DMPs).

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
  bool fitted_ = false;       // Whether a Step has run.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTROLLER_STEP_H_
