// The whole objective C(P, f_E, W) (docs/method.md §2), Q eliminated in closed form exactly as in
// the hybrid optimizer (so the two report comparable costs), as one smooth function of all
// free variables jointly, for the L-BFGS baseline (paper §4.3.1: plain L-BFGS over
// all of them).
#ifndef DEFORMPLAN_SOLVERS_JOINT_PLAN_FUNCTION_H_
#define DEFORMPLAN_SOLVERS_JOINT_PLAN_FUNCTION_H_

#include <ceres/first_order_function.h>

#include <Eigen/Core>
#include <atomic>
#include <map>
#include <vector>

#include "core/control/dmp.h"
#include "solvers/cone_force_parameterization.h"
#include "solvers/plan_objective.h"

namespace deformplan {

// The contact variables: per frame i = 0..T−1, the members of C_ENV (indices into
// PlanProblem::contact_candidates, as PlanState::contacts) and each member's cone frame, held
// fixed while the function is in use (the normal where the contact entered the set; exact on a
// ground plane, an approximation on curved obstacles).
struct JointContacts {
  std::vector<std::vector<int>> members;          // T lists.
  std::vector<std::vector<ContactFrame>> frames;  // Same shape as members.
};

// Force parameters θ per frame: column k of entry i (3 × |members[i]|) is member k's θ
// (see ConeForce).
using ForceParameters = std::vector<Eigen::Matrix3Xd>;

// x = [p_1 … p_T (n each) | θ of every (frame, member), frame-major | W (Dmp layout of
// PlanProblem::dmp, log τ included when periodic)]; p_0 = plan.initial is not a variable.
// The control targets are D(t_i; W) at t_i = i h, the forces f = ConeForce(θ), and
// C = Σ of PlanObjective's terms (its C_EOM residuals already include C_DMP's share).
//
// ∂C/∂P comes from PlanObjective's Ceres problem (forces and targets constant); ∂C/∂θ and
// ∂C/∂W by the chain rule through the terms linear in f_E and D: with r_i = s ⊙ g_i the EOM
// residual of frame i, ∂C/∂f_j = −2 (∂v_j/∂p_{i+1}) (s ⊙ r_i) + 2 (λ_ENV d_j² +
// λ_SHUFFLE |Π_t Δv_j|²/h²) f_j and ∂C/∂D_i = −2 s_u ⊙ r_i,u. In planar mode the gradient of
// the out-of-plane coordinates is zero (they keep p_0's values).
class JointPlanFunction final : public ceres::FirstOrderFunction {
 public:
  // `plan` must outlive the function; contact members must be valid candidate indices.
  // num_threads ≥ 1 for the Ceres evaluation and the per-frame chain rule.
  JointPlanFunction(const PlanProblem& plan, JointContacts contacts, int num_threads = 1);

  bool Evaluate(const double* x, double* cost, double* gradient) const override;
  int NumParameters() const override { return num_parameters_; }

  const Dmp& dmp() const { return dmp_; }
  // Calls of Evaluate so far (value-only and value-and-gradient alike).
  int num_evaluations() const { return num_evaluations_.load(); }
  const JointContacts& contacts() const { return contacts_; }

  // x from its parts (frames n × (T + 1), column 0 ignored; θ shaped like the members; W).
  Eigen::VectorXd Pack(const Trajectory& frames, const ForceParameters& theta,
                       const Eigen::VectorXd& w) const;
  Trajectory Frames(const double* x) const;  // n × (T + 1), column 0 = plan.initial.
  ForceParameters Theta(const double* x) const;
  Eigen::VectorXd DmpParameters(const double* x) const;
  // Targets D(t_i; W), forces ConeForce(θ) (3 × |candidates| per frame) and the members.
  PlanState State(const double* x) const;

  // Each term's share of C at x, and C_DMP = Σ_i |q_i − D_i|² with q_i eliminated.
  std::map<PlanTerm, double> TermCosts(const double* x) const;
  double DmpCost(const double* x) const;

 private:
  // Adds ∂C/∂θ and ∂C/∂W (through the EOM residuals and the contact terms) to gradient.
  void AddForceAndControllerGradient(const Trajectory& frames, const PlanState& state,
                                     const double* x, double* gradient) const;

  const PlanProblem& plan_;
  JointContacts contacts_;
  int num_threads_;
  Dmp dmp_;
  std::vector<int> theta_offsets_;  // T: offset of frame i's first θ in x.
  int w_offset_ = 0;
  int num_parameters_ = 0;
  mutable std::atomic<int> num_evaluations_{0};
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_JOINT_PLAN_FUNCTION_H_
