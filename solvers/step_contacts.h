// The contact solve inside one Newton iteration of a forward-simulation step: the friction
// cones of the plan (chapter Eq. 4.6, docs/method.md §2) on the vertices that touch, as one
// convex QCQP in the contact forces per iteration (docs/method.md §4).
#ifndef DEFORMPLAN_SOLVERS_STEP_CONTACTS_H_
#define DEFORMPLAN_SOLVERS_STEP_CONTACTS_H_

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/model/reduced_model.h"
#include "core/world/environment.h"
#include "solvers/modified_hessian.h"
#include "solvers/qcqp_settings.h"
#include "solvers/qcqp_solver.h"
#include "solvers/step_potential.h"

namespace deformplan {

// What the contact solve needs to know of the world; pointers not owned.
struct ContactModel {
  const ReducedModel* model = nullptr;
  const Environment* environment = nullptr;
  std::vector<int> candidates;  // Vertices that may touch.
  double friction = 0;          // μ > 0.
  double distance = 0;          // A candidate this close to the world is a contact, m.
  // Compliance added to the Delassus matrix, relative to its mean diagonal: makes the QCQP
  // strictly convex when there are more contact rows (3K) than coordinates.
  double regularization = 0;
  // QCQP solves per contact solve for the De Saxcé shift's fixed point (≥ 1; 1 is the plain
  // lagged shift), and the Anderson memory that accelerates it (≥ 1).
  int max_shift_iterations = 1;
  int shift_memory = 1;
  // Newton steps of the contact problem's dual (solvers/contact_dual_newton.h) per solve;
  // 0 = always the interior-point QCQP. A dual solve that does not meet its tolerance, or a
  // problem without compliance (regularization 0), falls back to the QCQP for the rest of
  // the contact solve.
  int dual_iterations = 0;
  // A dual solve is accepted when its stationarity residual, as a generalized force
  // L (x + Uᵀf) (N), is at most this × the contact solve's force_tolerance.
  double dual_tolerance = 1;
  QcqpSettings qcqp;
};

// The contacts of a step with the forces the Newton iterations carry.
struct StepContactState {
  HeldForces held;                   // Contact vertices and their forces f (3 × K).
  Eigen::Matrix3Xd start_positions;  // 3 × K: the contact vertices at p_i, the slip's origin.
  std::vector<Eigen::Vector3d> slip;  // K: the last predicted tangential motions y_t.
  std::optional<QcqpWarmStart> warm_start;  // The last interior-point solve's.
  int solves = 0;       // Contact problems solved so far in the step (dual or QCQP; a
                        // failed dual attempt is not counted).
  int qcqp_solves = 0;  // Of them by the interior-point QCQP.
};

// The contact set at p: the current contacts (a step's set only grows, so the iteration
// cannot cycle between sets) plus every candidate within `distance`; new contacts start with
// zero force and slip, and a changed set drops the warm start. `current` is the step's p_i:
// a new contact's position there is evaluated once, when it joins.
void GrowContacts(const ContactModel& world, const Eigen::VectorXd& p,
                  const Eigen::VectorXd& current, StepContactState* state);

// One contact solve at the Newton iterate p̄ of the step p_i → p_{i+1}. `gradient` g and
// `hessian` H̃ (positive definite) are the step's Newton system on the coordinates `free`
// with the forces f̄ of `state` held, so the Newton step with forces f is
//   Δp = H̃⁻¹ (−g + Bᵀ (f − f̄)),  B = (∂v_j/∂p)_j (3K × free).
// The contacts' motions y_j = Π_t (v_j(p_{i+1}) − v_j(p_i)) + n_j d_j(p_{i+1}) (tangential slip
// from v_j(p_i) = state->start_positions, and normal gap) are then affine in f, y = A f + b
// with A = B H̃⁻¹ Bᵀ (+ the compliance), and
//   min ½ fᵀ A f + (b + μ |y_t| n)ᵀ f  over the friction cones
// has as KKT conditions y + μ|y_t| n ∈ K*, f ∈ K, f ⊥ (y + μ|y_t| n) (De Saxcé): with the
// shift μ|y_t| held from a previous solve, its fixed point is Coulomb friction with no
// penetration. With world.dual_iterations > 0 each such problem is first solved in its dual
// (solvers/contact_dual_newton.h, |free| unknowns: the first from −Uᵀf̄ by continuation in
// the compliance, the next from the last dual point) while that meets world.dual_tolerance,
// else by the interior-point QCQP (warm-started from its last solve). The shift is iterated
// on this linearization (Anderson-accelerated, starting from the last Newton iteration's
// slip) until a solve moves Bᵀ f by at most `force_tolerance` (N) or max_shift_iterations
// solves are spent. On kSolved it replaces the
// forces, slips and warm start of `state` and sets *force_change = Bᵀ (f − f̄) (|free|);
// if the first problem's QCQP fails it leaves `state` and returns the status.
QcqpStatus SolveStepContacts(const ContactModel& world, const Eigen::VectorXd& p_bar,
                             const std::vector<int>& free,
                             const Eigen::VectorXd& gradient, const ModifiedHessian& hessian,
                             double force_tolerance, StepContactState* state,
                             Eigen::VectorXd* force_change);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_STEP_CONTACTS_H_
