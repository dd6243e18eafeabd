// Open-loop forward simulation of the reduced dynamics (docs/method.md §4: the DMP drives it
// open-loop, q(t) = D(t), on the reduced model): replays a controller step by step in the
// plan's coordinates, with the plan's kinetic sum, Coulomb friction contact against the static
// environment, an optional trajectory-dependent external force such as fluid drag, and the
// plan's planar restriction.
#ifndef DEFORMPLAN_SOLVERS_FORWARD_SIMULATOR_H_
#define DEFORMPLAN_SOLVERS_FORWARD_SIMULATOR_H_

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/base/unset.h"
#include "core/control/dmp.h"
#include "core/model/generalized_force.h"
#include "core/model/reduced_model.h"
#include "core/world/environment.h"
#include "solvers/qcqp_settings.h"
#include "solvers/step_contacts.h"
#include "solvers/step_potential.h"

namespace deformplan {

// The open-loop control force q(t) ∈ R^r on the deformation coordinates u.
using Controller = std::function<Eigen::VectorXd(double t)>;
// q(t) = D(t; W) of a DMP (num_outputs must equal the model's r).
Controller MakeDmpController(const Dmp& dmp, Eigen::VectorXd parameters);
// q(t) = 0 ∈ R^r: a passive body.
Controller MakeZeroController(int num_modes);

// The first three fields mirror scene keys and have no default here: SimulationOptionsFor
// (solvers/controller_replay.h) sets them from the plan; IsValid rejects kUnset.
struct ForwardSimulationOptions {
  double time_step = kUnset;  // h, s; > 0 (horizon.time_step).
  double friction = kUnset;   // Coulomb μ; > 0 (a frictionless cone has no interior for the QCQP).
  // A candidate whose signed environment distance at a Newton iterate is at most this is a
  // contact of the step, m; ≥ 0 (contact.distance_threshold, the plan's ε1).
  double contact_distance = kUnset;
  int max_newton_iterations = 40;  // Per attempt of a step or substep; ≥ 1.
  // A step is solved when |g|∞ ≤ this × F and, with contacts, the last contact solve changed
  // the generalized contact force Bᵀf by at most contact_tolerance × F; F = M max(|gravity|, 1 m/s²) +
  // |q(t_i)| is the step's force scale (but at least 100 × the kinetic sum's rounding error,
  // StepPotential::rounding_force, which grows as 1/h²). In (0, 1).
  double residual_tolerance = 1e-9;
  // The De Saxcé fixed point converges linearly (sliding contacts halve its error per
  // iteration), so the forces get their own, looser test: 1e-6 F is 0.1 mN on the letter T's
  // 150 N, an acceleration error of 1e-5 m/s². In [residual_tolerance, 1).
  double contact_tolerance = 1e-6;
  // A step that is not solved within max_newton_iterations (or whose contact QCQP fails) is
  // redone as two steps of h/2, recursively, at most this many times (2^max_halvings
  // substeps); ≥ 0.
  int max_halvings = 4;
  // Compliance added to the contact problem's Delassus matrix, relative to its mean
  // diagonal; in [0, 1e-3]. It makes the QCQP strictly convex when contacts outnumber the
  // coordinates; the gap it allows is this × h² g-sized, far below contact_distance.
  double contact_regularization = 1e-9;
  // QCQP solves per Newton iteration for the De Saxcé shift's fixed point on that iteration's
  // linearization (SolveStepContacts), Anderson-accelerated with shift_memory past solves; ≥ 1
  // each (max_shift_iterations = 1 is the plain shift lagged by one Newton iteration).
  int max_shift_iterations = 12;
  int shift_memory = 6;
  // When > 0, each of those contact problems is first solved in its dual on the step's free
  // coordinates (solvers/contact_dual_newton.h: semismooth Newton, one |free| × |free|
  // factorization per iteration), at most this many Newton steps; ≥ 0. 0 (the default) =
  // always the interior-point QCQP: on the letter T the dual path was slower (a third of its
  // solves fell back) and, at 30 steps, its fallbacks changed the trajectory (README,
  // "deformplan_simulate"). Without compliance (contact_regularization 0) the QCQP is used.
  int contact_dual_iterations = 0;
  // A dual solve is accepted when its stationarity residual as a generalized force is at
  // most this × contact_tolerance × F; otherwise the QCQP takes that and the rest of the
  // contact solve's problems (the fallback). In (0, 1].
  double contact_dual_tolerance = 1e-2;
  QcqpSettings qcqp;  // The per-iteration friction-cone QCQP.

  // False, naming the field and value in *why, if a field is out of range.
  bool IsValid(std::string* why) const;
};

// What the body feels besides its own model and the environment; every field optional.
struct SimulationCoupling {
  std::vector<int> contact_candidates;  // Vertices that may touch; empty = every vertex.
  // Q(p_{i+1}, p_i) on every step, e.g. a FluidDrag built with the same time step (a swimmer:
  // pair it with an empty Environment); null for none. Not owned.
  const GeneralizedForce* external_force = nullptr;
  KineticSum kinetic;  // The plan's kinetic sum; empty = every vertex with unit weight.
  // Coordinates of p held at p_0's values (planar mode: OutOfPlaneCoordinates), ascending.
  std::vector<int> fixed_coordinates;
};

// How one step ended.
enum class StepStatus {
  kConverged,              // The tolerances were met in one step of h.
  kConvergedWithSubsteps,  // Met with the step split into 2^halvings substeps.
  kNotConverged,  // Not met even with max_halvings: the step ends at the last substep's last
                  // iterate, and the simulation continues (the statuses report it).
  kDiverged,      // A non-finite configuration: the simulation stops at this step.
};
const char* ToString(StepStatus status);

struct SimulationStep {
  StepStatus status = StepStatus::kDiverged;
  int halvings = 0;           // The step ran as 2^halvings substeps.
  int newton_iterations = 0;  // Over all attempts and substeps.
  int contact_solves = 0;     // Contact problems over all attempts and substeps (dual or QCQP).
  int qcqp_solves = 0;        // Of them by the interior-point QCQP.
  std::vector<int> contacts;  // K contact vertices of the (last sub)step.
  Eigen::Matrix3Xd forces;    // 3 × K world-frame contact forces, N.
  double residual = 0;        // |g|∞ / F at the end of the (last sub)step.
  double seconds = 0;         // Wall time of the step.
};

struct ForwardSimulationResult {
  Eigen::MatrixXd trajectory;         // n × (S + 1): p_0 … p_S, S the steps completed.
  std::vector<SimulationStep> steps;  // S entries, plus a last kDiverged one if it stopped.
  double seconds = 0;                 // Total wall time.
  // Process CPU time over the run: on a shared machine the wall time is inflated, this is
  // not (the simulator is single-threaded, so it is the run's own unless other threads of
  // the process work meanwhile).
  double cpu_seconds = 0;

  // Every step kConverged or kConvergedWithSubsteps.
  bool AllConverged() const;
  // Steps per status name (only statuses that occur).
  std::map<std::string, int> StatusCounts() const;
  // One line: steps, statuses, Newton iterations and contact solves per step, wall time.
  std::string BriefReport() const;
};

// Each step finds p_{i+1} as a minimizer of the backward-Euler incremental potential E of
// solvers/step_potential.h (its gradient is the plan's C_EOM residual g_i with q_i = D(t_i)),
// subject to the friction cones of the contacts:
//   - Newton with a descent guarantee: the Hessian (symmetrized; the drag's Jacobian is not
//     symmetric) is made positive definite by ModifiedHessian (a diagonal shift without
//     contacts, an eigenvalue flip with them), and an Armijo backtracking
//     line search on E (with the contact forces held, plus the trapezoidal work of the drag
//     along the step) accepts the step, so an indefinite Hessian (large rotations, compressed
//     RS strains) cannot send the iteration uphill;
//   - in every Newton iteration with contacts, one convex QCQP in the forces on that Newton
//     system (SolveStepContacts: regularized, warm-started from the previous iteration, the
//     De Saxcé shift iterated to its fixed point from the last slip, Anderson-accelerated),
//     so forces and configuration converge together;
//   - a step that does not meet its tolerance in max_newton_iterations is halved
//     (max_halvings), then reported as kNotConverged; it never stops the simulation silently.
// The discretization is implicit (backward) Euler: contacts are inelastic and elastic
// vibrations are damped numerically.
//
// Holds pointers to `model`, `environment` and the external force, which must outlive it. Run
// is const and keeps its scratch local, so one instance may run several simulations at once.
class ForwardSimulator {
 public:
  // Errors on invalid options, candidates, kinetic set or fixed coordinates.
  static StatusOr<ForwardSimulator> Create(const ReducedModel& model,
                                           const Environment& environment,
                                           const ForwardSimulationOptions& options,
                                           SimulationCoupling coupling = {});

  // Simulates `num_steps` steps from p_0 (n) with p_{−1} = `p_previous` (n); a body starting
  // at rest has p_previous = p_0, one moving at velocity v has p_previous ≈ p_0 − h v. The
  // control of step i (producing p_{i+1}) is q(t_i), t_i = i h (a substep starting at t reads
  // q(t)). Errors on wrong sizes or a controller output of the wrong size; numerical outcomes
  // are step statuses.
  StatusOr<ForwardSimulationResult> Run(const Eigen::VectorXd& p_0,
                                        const Eigen::VectorXd& p_previous,
                                        const Controller& controller, int num_steps) const;

  const ForwardSimulationOptions& options() const { return options_; }

 private:
  ForwardSimulator(const ReducedModel& model, const Environment& environment,
                   const ForwardSimulationOptions& options, SimulationCoupling coupling);

  struct Attempt;
  struct Motion;
  // One attempt at the step from `motion` over h / 2^level without splitting it.
  Attempt Solve(const Motion& motion, const Eigen::VectorXd& control, double force_scale,
                int level) const;
  // The step from `motion` over h / 2^level, halved while it fails; accumulates into *step.
  Motion Advance(const Motion& motion, const Controller& controller, double t, double gravity,
                 int level, SimulationStep* step) const;

  const ReducedModel* model_;
  const Environment* environment_;
  ForwardSimulationOptions options_;
  SimulationCoupling coupling_;
  std::vector<int> free_;  // The coordinates the steps solve for (all but the fixed ones).
  ContactModel contact_model_;
  // The external force for each substep level m (time step h / 2^m); [0] is the given one.
  std::vector<const GeneralizedForce*> external_forces_;
  std::vector<std::unique_ptr<GeneralizedForce>> owned_forces_;  // Levels ≥ 1.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_FORWARD_SIMULATOR_H_
