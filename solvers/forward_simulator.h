// Open-loop forward simulation of the reduced dynamics (docs/method.md §4: the DMP drives it
// open-loop, q(t) = D(t), on the reduced model): replays a controller step by step, with
// Coulomb friction contact against the static environment and an optional trajectory-dependent
// external force such as fluid drag.
#ifndef DEFORMPLAN_SOLVERS_FORWARD_SIMULATOR_H_
#define DEFORMPLAN_SOLVERS_FORWARD_SIMULATOR_H_

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/control/dmp.h"
#include "core/world/environment.h"
#include "core/model/generalized_force.h"
#include "core/model/reduced_model.h"
#include "core/base/status.h"
#include "core/base/unset.h"
#include "residuals/eom_residual.h"
#include "solvers/qcqp_settings.h"
#include "solvers/qcqp_solver.h"

namespace deformplan {

// The open-loop control force q(t) ∈ R^r on the deformation coordinates u.
using Controller = std::function<Eigen::VectorXd(double t)>;
// q(t) = D(t; W) of a DMP (num_outputs must equal the model's r).
Controller MakeDmpController(const Dmp& dmp, Eigen::VectorXd parameters);
// q(t) = 0 ∈ R^r: a passive body.
Controller MakeZeroController(int num_modes);

// The first three fields mirror scene keys and have no default here: ReplayController and the
// tools set them from the plan (the scene schema holds the one default); IsValid rejects kUnset.
struct ForwardSimulationOptions {
  double time_step = kUnset;  // h, s; > 0 (horizon.time_step).
  double friction = kUnset;   // Coulomb μ; > 0 (a frictionless cone has no interior for the QCQP).
  // A vertex whose signed environment distance at the current guess of p_{i+1} is at most
  // this (or that carries a force) is a contact of the step, m; ≥ 0
  // (contact.distance_threshold, the plan's ε1).
  double contact_distance = kUnset;
  int max_contact_iterations = 30;  // Force solve ↔ Newton alternations per step; ≥ 1.
  int max_newton_iterations = 30;   // Newton iterations per p_{i+1} solve; ≥ 1.
  // Newton stops when |g(p_{i+1})|∞ ≤ this × F, F = M max(|gravity|, 1 m/s²) the force scale;
  // in (0, 1).
  double residual_tolerance = 1e-10;
  // The contact iteration stops when p_{i+1} moves by at most this (∞-norm over u, c and w)
  // between two iterations on an unchanged contact set, so the centre of mass's acceleration
  // is exact to step_tolerance / h² m/s²; in (0, 1). (A criterion on the forces would not do:
  // stiff modes make the Delassus matrix nearly singular, so force components that barely move
  // the body are poorly determined and need not settle.)
  double step_tolerance = 1e-12;
  QcqpSettings qcqp;  // The per-step friction-cone QCQP.

  // False, naming the field and value in *why, if a field is out of range.
  bool IsValid(std::string* why) const;
};

// How one step ended.
enum class StepStatus {
  kConverged,             // Newton and the contact iteration met their tolerances.
  kMaxContactIterations,  // max_contact_iterations alternations without meeting step_tolerance;
                          // p_{i+1} solves the EOM for the last forces (simulation continues).
  kNewtonFailed,          // No step reduced |g| before residual_tolerance (simulation stops).
  kContactSolveFailed,    // The QCQP did not end kSolved (simulation stops).
};
const char* ToString(StepStatus status);

struct SimulationStep {
  StepStatus status = StepStatus::kNewtonFailed;
  int contact_iterations = 0;  // QCQP solves.
  int newton_iterations = 0;   // Newton iterations over all solves of the step.
  std::vector<int> contacts;   // K contact vertices of the step.
  Eigen::Matrix3Xd forces;     // 3 × K world-frame contact forces f_E,j,i, N.
  double residual = 0;         // |g(p_{i+1})|∞ at the end of the step.
  double seconds = 0;          // Wall time of the step.
};

struct ForwardSimulationResult {
  Eigen::MatrixXd trajectory;         // n × (S + 1): p_0 … p_S, S the steps completed.
  std::vector<SimulationStep> steps;  // S entries; a failed last step is included.
  double seconds = 0;                 // Total wall time.

  bool AllConverged() const;
  // One line: steps, statuses, contact iterations and the mean / max wall time per step.
  std::string BriefReport() const;
};

// Each step finds p_{i+1} with
//   g(p_{i+1}, f) = Σ_k m_k (∂v_k/∂p)ᵀ (v_k(p_{i+1}) − 2 v_k(p_i) + v_k(p_{i−1})) / h²
//                   + ∇P(p_{i+1}) − [q(t_i); 0] − Σ_j (∂v_j/∂p)ᵀ f_j − Q(p_{i+1}, p_i) = 0,
// the C_EOM equations of the frame (EomResidual with the control applied in full; Q the
// optional external force, zero without one), and contact
// forces f_j in the friction cones of the contact vertices. Minimizing |g|² over f alone would
// not produce friction (for a sliding block f_t = 0 already gives g = 0 at the free-sliding
// p_{i+1}), so the forces come from the Gauss principle instead: with H = ∂g/∂p and
// B = (∂v_j/∂p)_j (3K × n) at the current p̄, the contact "velocities"
//   y_j = Π_t (v_j(p_{i+1}) − v_j(p_i)) + n_j d_j(p_{i+1})   (tangential slip and normal gap)
// are affine in f, y = A f + b with the Delassus matrix A = B H⁻¹ Bᵀ, and the per-step QCQP
//   min ½ fᵀ A f + (b + μ |y_t| n)ᵀ f   over the friction cones
// has as KKT conditions y + μ|y_t| n ∈ K*, f ∈ K, f ⊥ (y + μ|y_t| n): with the De Saxcé shift
// μ|y_t| n taken from the previous iteration, its fixed point is exact Coulomb friction (no
// penetration d ≥ 0, sticking, or sliding with f_t = −μ f_n y_t/|y_t| and zero gap). The
// step alternates this QCQP with Newton on g(·, f) = 0 until p_{i+1} settles. The
// discretization is implicit (backward) Euler: contacts are inelastic and elastic vibrations
// are damped numerically.
//
// Holds pointers to `model`, `environment` and the external force, which must outlive it. Run is const and keeps
// its scratch local, so one instance may run several simulations concurrently.
class ForwardSimulator {
 public:
  // `contact_candidates`: the vertices that may touch the environment (e.g. the surface
  // vertices); empty = every model vertex. `external_force`: Q(p_{i+1}, p_i) added to every
  // step, e.g. a FluidDrag built with the same time step (a swimmer: pair it with an empty
  // Environment, which never makes contacts); null for none. Not owned. Errors on invalid
  // options or candidates.
  static StatusOr<ForwardSimulator> Create(const ReducedModel& model,
                                           const Environment& environment,
                                           const ForwardSimulationOptions& options,
                                           std::vector<int> contact_candidates = {},
                                           const GeneralizedForce* external_force = nullptr);

  // Simulates `num_steps` steps from p_0 (n) with p_{−1} = `p_previous` (n); a body starting
  // at rest has p_previous = p_0, one moving at velocity v has p_previous ≈ p_0 − h v. The
  // control of step i (producing p_{i+1}) is q(t_i), t_i = i h. Errors on wrong sizes or a
  // controller output of the wrong size; numerical outcomes are step statuses.
  StatusOr<ForwardSimulationResult> Run(const Eigen::VectorXd& p_0,
                                        const Eigen::VectorXd& p_previous,
                                        const Controller& controller, int num_steps) const;

  const ForwardSimulationOptions& options() const { return options_; }

 private:
  ForwardSimulator(const ReducedModel& model, const Environment& environment,
                   const ForwardSimulationOptions& options, std::vector<int> contact_candidates,
                   const GeneralizedForce* external_force);

  struct StepInput;
  // The contacts of a step with their forces f_E (3 × K) and the last slips y_t (K).
  struct ContactState {
    std::vector<int> vertices;
    Eigen::Matrix3Xd forces;
    std::vector<Eigen::Vector3d> slip;
  };
  // One contact QCQP: minimize ½ fᵀ A f + shiftedᵀ f over the friction cones at `normals`;
  // y(f) = A f + y_offset is the contact points' motion.
  struct ContactProgram {
    Eigen::MatrixXd delassus;  // A (3K × 3K).
    Eigen::VectorXd y_offset;  // (3K)
    Eigen::VectorXd shifted;   // y_offset + μ |y_t| n, per contact (3K).
    Eigen::Matrix3Xd normals;  // (3 × K)
  };
  SimulationStep Step(const StepInput& input, Eigen::VectorXd* p_next) const;
  ContactState NextContacts(const Eigen::VectorXd& p, const ContactState& now) const;
  // g = g(p̄, f̄) and h = ∂g/∂p at p̄ (the step's equations, evaluated by Step).
  ContactProgram Linearize(const StepInput& input, const Eigen::VectorXd& g,
                           const Eigen::MatrixXd& h, const Eigen::VectorXd& p,
                           const ContactState& state) const;
  bool SolveContactForces(const ContactProgram& program, std::optional<QcqpWarmStart>* warm_start,
                          ContactState* state) const;

  const ReducedModel* model_;
  const Environment* environment_;
  const GeneralizedForce* external_force_;  // Null for none.
  ForwardSimulationOptions options_;
  std::vector<int> candidates_;
  EomWeights weights_;  // λ_EOM = 1, λ_DMP ≫ 1; kinetic sum over all vertices, unit weights.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_FORWARD_SIMULATOR_H_
