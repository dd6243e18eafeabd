// The f_E-step of the hybrid optimizer (docs/method.md §5.3): per frame, the contact forces
// that minimize C_EOM + C_ENV + C_SHUFFLE at fixed P and Q, inside the friction cones.
#ifndef DEFORMPLAN_SOLVERS_CONTACT_FORCE_STEP_H_
#define DEFORMPLAN_SOLVERS_CONTACT_FORCE_STEP_H_

#include <optional>
#include <utility>
#include <vector>

#include "solvers/contact_force_batch.h"
#include "solvers/plan_problem.h"
#include "solvers/qcqp_problem.h"

namespace deformplan {

struct ContactForceStepReport {
  int frames_solved = 0;     // Frames with contacts whose QCQP ended kSolved.
  int frames_failed = 0;     // Frames with contacts whose QCQP ended otherwise (forces kept).
  int contacts = 0;          // Touching contacts (given a force) over all frames.
  int warm_started = 0;      // Frames started from their previous solution.
  int newton_steps = 0;      // Interior-point iterations over all frames.
};

// For frame i with contacts C_i, the residual of its equations is r(f) = r₀ − B f with
// B = S [J_1ᵀ … J_Kᵀ] (n × 3K, J_j = ∂v_j/∂p at p_{i+1}, S the EOM scale), so
//   C(f) = |r₀ − B f|² + Σ_j (λ_ENV d_j² + λ_SHUFFLE |Π_t Δv_j|² / h²) |f_j|²
// and the QCQP has H = 2 (BᵀB + diag(c_j) ⊗ I₃) and g = −2 Bᵀ r₀, one friction cone per
// contact with the environment normal at the contact's closest point.
class ContactForceStep {
 public:
  // `plan` must outlive the step; fails on invalid settings.
  static StatusOr<ContactForceStep> Create(const PlanProblem& plan, const QcqpSettings& settings);

  // The members of `contacts` (indices into contact_candidates) of frame i whose vertex at
  // p_{i+1}, where their force acts, is within plan.touch_distance of the world: the only
  // contacts the step gives a force (issue 10: no support from a distance).
  std::vector<int> TouchingContacts(const Trajectory& frames, int frame,
                                    const std::vector<int>& contacts) const;

  // Builds frame i's QCQP over the forces of `contacts` (indices into contact_candidates).
  StatusOr<QcqpProblem> BuildFrame(const Trajectory& frames, const Eigen::VectorXd& dmp_target,
                                   int frame, const std::vector<int>& contacts) const;

  // Solves every frame with touching contacts (in parallel, warm-started) and writes the
  // forces of its touching contacts into *forces (other entries zeroed). Frames whose solve
  // fails keep their previous forces.
  ContactForceStepReport Solve(const Trajectory& frames, const Eigen::MatrixXd& dmp_targets,
                               const std::vector<std::vector<int>>& contacts,
                               ContactForces* forces);

  // The per-frame warm starts carried between Solves (ContactForceBatch::warm_starts).
  const std::vector<std::optional<QcqpWarmStart>>& warm_starts() const {
    return batch_.warm_starts();
  }
  void RestoreWarmStarts(std::vector<std::optional<QcqpWarmStart>> warm_starts) {
    batch_.RestoreWarmStarts(std::move(warm_starts));
  }

 private:
  ContactForceStep(const PlanProblem& plan, ContactForceBatch batch)
      : plan_(&plan), batch_(std::move(batch)) {}

  const PlanProblem* plan_;
  ContactForceBatch batch_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTACT_FORCE_STEP_H_
