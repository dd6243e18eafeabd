#include "solvers/forward_simulator.h"

#include <glog/logging.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>

#include "residuals/eom_residual.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_solver.h"

namespace deformplan {
namespace {

// λ_DMP ≫ λ_EOM = 1 applies the control in full: EomResidual's u-rows are then g scaled by
// sqrt(λ_DMP / (1 + λ_DMP)) = 1 − 5e-13, so its value and Jacobian are g and ∂g/∂p.
constexpr double kDmpWeight = 1e12;

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The equations g(p, f) = 0 of one step for fixed contact forces.
class StepEquations {
 public:
  StepEquations(const ReducedModel& model, const EomWeights& weights, double time_step,
                const Eigen::VectorXd& control, const Eigen::VectorXd& current,
                const Eigen::VectorXd& previous, const std::vector<int>& contacts,
                const Eigen::Matrix3Xd& forces, const GeneralizedForce* external_force)
      : residual_(model, weights,
                  EomFrameData{time_step, control, contacts, forces, external_force}, false),
        current_(current),
        previous_(previous) {}

  // g (n) and, if `jacobian` is non-null, H = ∂g/∂p (n × n), at p.
  void Evaluate(const Eigen::VectorXd& p, Eigen::VectorXd* g, Eigen::MatrixXd* jacobian) const {
    const int n = static_cast<int>(p.size());
    const double* blocks[] = {p.data(), current_.data(), previous_.data()};
    g->resize(n);
    RowMajorMatrix h(n, n);
    double* jacobians[] = {h.data(), nullptr, nullptr};
    CHECK(residual_.Evaluate(blocks, g->data(), jacobian ? jacobians : nullptr));
    if (jacobian) *jacobian = h;
  }

 private:
  EomResidual residual_;
  const Eigen::VectorXd& current_;
  const Eigen::VectorXd& previous_;
};

// Newton with backtracking on |g|: solves g(p) = 0 in place. Returns false when no step
// reduces |g| before |g|∞ ≤ tolerance or max_iterations ran out.
bool SolveNewton(const StepEquations& equations, int max_iterations, double tolerance,
                 Eigen::VectorXd* p, int* iterations, double* residual) {
  Eigen::VectorXd g, trial_g;
  Eigen::MatrixXd h;
  equations.Evaluate(*p, &g, &h);
  for (int it = 0; it < max_iterations; ++it) {
    if (g.lpNorm<Eigen::Infinity>() <= tolerance) break;
    ++*iterations;
    const Eigen::VectorXd step = -h.partialPivLu().solve(g);
    if (!step.allFinite()) break;
    // The step is a Newton step of the incremental potential whose gradient g is; halving
    // guards the first iterations of large rotations.
    bool accepted = false;
    for (double length = 1.0; length > 1e-6 && !accepted; length *= 0.5) {
      const Eigen::VectorXd trial = *p + length * step;
      equations.Evaluate(trial, &trial_g, nullptr);
      if (trial_g.allFinite() && trial_g.squaredNorm() < g.squaredNorm()) {
        *p = trial;
        accepted = true;
      }
    }
    if (!accepted) break;
    equations.Evaluate(*p, &g, &h);
  }
  *residual = g.lpNorm<Eigen::Infinity>();
  return *residual <= tolerance;
}

// Π_t x = x − n nᵀ x.
Eigen::Vector3d Tangential(const Eigen::Vector3d& x, const Eigen::Vector3d& n) {
  return x - n * n.dot(x);
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Controller MakeDmpController(const Dmp& dmp, Eigen::VectorXd parameters) {
  CHECK_EQ(parameters.size(), dmp.num_parameters());
  return [dmp, parameters = std::move(parameters)](double t) { return dmp.Value(parameters, t); };
}

Controller MakeZeroController(int num_modes) {
  CHECK_GE(num_modes, 0);
  return [num_modes](double) { return Eigen::VectorXd::Zero(num_modes).eval(); };
}

bool ForwardSimulationOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& field, double value, const char* rule) {
    std::ostringstream message;
    message << "ForwardSimulationOptions." << field << " = " << value << ": must be " << rule;
    if (why) *why = message.str();
    return false;
  };
  if (!(time_step > 0)) return fail("time_step", time_step, "> 0");
  if (!(friction > 0)) return fail("friction", friction, "> 0");
  if (!(contact_distance >= 0)) return fail("contact_distance", contact_distance, ">= 0");
  if (max_contact_iterations < 1)
    return fail("max_contact_iterations", max_contact_iterations, ">= 1");
  if (max_newton_iterations < 1)
    return fail("max_newton_iterations", max_newton_iterations, ">= 1");
  if (!(residual_tolerance > 0 && residual_tolerance < 1))
    return fail("residual_tolerance", residual_tolerance, "in (0, 1)");
  if (!(step_tolerance > 0 && step_tolerance < 1))
    return fail("step_tolerance", step_tolerance, "in (0, 1)");
  std::string qcqp_why;
  if (!qcqp.IsValid(&qcqp_why)) {
    if (why) *why = "ForwardSimulationOptions.qcqp: " + qcqp_why;
    return false;
  }
  return true;
}

const char* ToString(StepStatus status) {
  switch (status) {
    case StepStatus::kConverged:
      return "Converged";
    case StepStatus::kMaxContactIterations:
      return "MaxContactIterations";
    case StepStatus::kNewtonFailed:
      return "NewtonFailed";
    case StepStatus::kContactSolveFailed:
      return "ContactSolveFailed";
  }
  LOG(FATAL) << "unknown StepStatus " << static_cast<int>(status);
  return "";
}

bool ForwardSimulationResult::AllConverged() const {
  return std::all_of(steps.begin(), steps.end(),
                     [](const SimulationStep& s) { return s.status == StepStatus::kConverged; });
}

std::string ForwardSimulationResult::BriefReport() const {
  int converged = 0, contact_iterations = 0;
  double max_seconds = 0;
  for (const SimulationStep& s : steps) {
    converged += s.status == StepStatus::kConverged;
    contact_iterations += s.contact_iterations;
    max_seconds = std::max(max_seconds, s.seconds);
  }
  const double num_steps = std::max<double>(1.0, static_cast<double>(steps.size()));
  std::ostringstream out;
  out << steps.size() << " steps, " << converged << " converged";
  if (!steps.empty() && steps.back().status != StepStatus::kConverged)
    out << ", last " << ToString(steps.back().status);
  out << ", " << contact_iterations / num_steps << " contact solves/step, wall time "
      << 1e3 * seconds / num_steps << " ms/step mean, " << 1e3 * max_seconds << " ms max";
  return out.str();
}

StatusOr<ForwardSimulator> ForwardSimulator::Create(const ReducedModel& model,
                                                    const Environment& environment,
                                                    const ForwardSimulationOptions& options,
                                                    std::vector<int> contact_candidates,
                                                    const GeneralizedForce* external_force) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  for (int v : contact_candidates)
    if (v < 0 || v >= model.num_vertices())
      return Status::Error("ForwardSimulator: contact candidate " + std::to_string(v) +
                           " is not a vertex index in [0, " + std::to_string(model.num_vertices()) +
                           ")");
  return ForwardSimulator(model, environment, options, std::move(contact_candidates),
                          external_force);
}

ForwardSimulator::ForwardSimulator(const ReducedModel& model, const Environment& environment,
                                   const ForwardSimulationOptions& options,
                                   std::vector<int> contact_candidates,
                                   const GeneralizedForce* external_force)
    : model_(&model),
      environment_(&environment),
      external_force_(external_force),
      options_(options),
      candidates_(std::move(contact_candidates)) {
  weights_.eom = 1.0;
  weights_.dmp = kDmpWeight;
  weights_.kinetic_vertices.resize(model.num_vertices());
  std::iota(weights_.kinetic_vertices.begin(), weights_.kinetic_vertices.end(), 0);
  weights_.kinetic_weights = Eigen::VectorXd::Ones(model.num_vertices());
  if (candidates_.empty()) candidates_ = weights_.kinetic_vertices;
}

struct ForwardSimulator::StepInput {
  const Eigen::VectorXd& current;   // p_i.
  const Eigen::VectorXd& previous;  // p_{i−1}.
  const Eigen::VectorXd& control;   // q(t_i).
  double force_scale;               // F of the tolerances, N.
};

StatusOr<ForwardSimulationResult> ForwardSimulator::Run(const Eigen::VectorXd& p_0,
                                                        const Eigen::VectorXd& p_previous,
                                                        const Controller& controller,
                                                        int num_steps) const {
  const int n = model_->dof();
  if (p_0.size() != n || p_previous.size() != n)
    return Status::Error("ForwardSimulator::Run: p_0 has " + std::to_string(p_0.size()) +
                         " and p_previous " + std::to_string(p_previous.size()) +
                         " entries; the model has n = " + std::to_string(n));
  if (num_steps < 0)
    return Status::Error("ForwardSimulator::Run: num_steps = " + std::to_string(num_steps) +
                         " must be >= 0");
  // F = M max(|g|, 1 m/s²), |g| from the gravity part of ∇P: ∂P/∂c = −M g.
  Eigen::VectorXd gradient;
  model_->Potential(p_0, &gradient, nullptr);
  const double mass = model_->total_mass();
  const double force_scale =
      mass * std::max(gradient.segment<3>(model_->layout().c()).norm() / mass, 1.0);

  const auto start = std::chrono::steady_clock::now();
  ForwardSimulationResult result;
  std::vector<Eigen::VectorXd> frames = {p_previous, p_0};
  for (int i = 0; i < num_steps; ++i) {
    const Eigen::VectorXd control = controller(i * options_.time_step);
    if (control.size() != model_->num_modes())
      return Status::Error("ForwardSimulator::Run: the controller returned " +
                           std::to_string(control.size()) +
                           " values at t = " + std::to_string(i * options_.time_step) +
                           "; the model has r = " + std::to_string(model_->num_modes()));
    const StepInput input{frames.back(), frames[frames.size() - 2], control, force_scale};
    Eigen::VectorXd next;
    result.steps.push_back(Step(input, &next));
    const StepStatus status = result.steps.back().status;
    if (status == StepStatus::kNewtonFailed || status == StepStatus::kContactSolveFailed) break;
    frames.push_back(std::move(next));
  }
  result.trajectory.resize(n, static_cast<Eigen::Index>(frames.size()) - 1);
  for (size_t k = 1; k < frames.size(); ++k) result.trajectory.col(k - 1) = frames[k];
  result.seconds = SecondsSince(start);
  return result;
}

// The step's contact set at the guess p̄: candidates within reach plus every vertex that
// carries a force; forces and slips of persisting contacts carry over, new ones start at 0.
ForwardSimulator::ContactState ForwardSimulator::NextContacts(const Eigen::VectorXd& p,
                                                              const ContactState& now) const {
  VertexEvaluation at_guess;
  model_->EvaluateVertices(p, candidates_, Derivatives::kNone, &at_guess);
  ContactState next;
  for (size_t k = 0; k < candidates_.size(); ++k) {
    const int v = candidates_[k];
    const bool loaded = std::find(now.vertices.begin(), now.vertices.end(), v) != now.vertices.end();
    if (loaded || environment_->Query(at_guess.positions.col(k), options_.contact_distance))
      next.vertices.push_back(v);
  }
  next.forces = Eigen::Matrix3Xd::Zero(3, next.vertices.size());
  next.slip.assign(next.vertices.size(), Eigen::Vector3d::Zero());
  for (size_t k = 0; k < next.vertices.size(); ++k) {
    const auto it = std::find(now.vertices.begin(), now.vertices.end(), next.vertices[k]);
    if (it == now.vertices.end()) continue;
    next.forces.col(k) = now.forces.col(it - now.vertices.begin());
    next.slip[k] = now.slip[it - now.vertices.begin()];
  }
  return next;
}

// The contact QCQP of one iteration, linearized at p̄ with the current forces f̄:
// y(f) = y(p̄) + B Δp, Δp = H⁻¹ (Bᵀ (f − f̄) − g(p̄, f̄)), so y(f) = A f + b with the Delassus
// matrix A = B H⁻¹ Bᵀ; the friction term b + μ |y_t| n (De Saxcé) uses the last slips.
ForwardSimulator::ContactProgram ForwardSimulator::Linearize(const StepInput& input,
                                                             const Eigen::VectorXd& g,
                                                             const Eigen::MatrixXd& h,
                                                             const Eigen::VectorXd& p,
                                                             const ContactState& state) const {
  const int n = model_->dof();
  const int k = static_cast<int>(state.vertices.size());
  VertexEvaluation at_guess, at_current;
  model_->EvaluateVertices(p, state.vertices, Derivatives::kFirst, &at_guess);
  model_->EvaluateVertices(input.current, state.vertices, Derivatives::kNone, &at_current);
  Eigen::MatrixXd b_matrix(3 * k, n);
  Eigen::VectorXd offset(3 * k);  // y at p̄ with the forces f̄: v(p̄) − o.
  ContactProgram program;
  program.normals.resize(3, k);
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d x = at_guess.positions.col(j);
    const std::optional<EnvironmentPoint> point = environment_->Query(x);
    CHECK(point.has_value()) << "a contact without an environment";
    const Eigen::Vector3d& normal = point->normal;
    program.normals.col(j) = normal;
    b_matrix.middleRows(3 * j, 3) = at_guess.jacobians[j];
    offset.segment<3>(3 * j) =
        Tangential(x - at_current.positions.col(j), normal) + normal * point->signed_distance;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(h);
  const Eigen::MatrixXd h_inv_bt = lu.solve(b_matrix.transpose());  // n × 3K.
  program.delassus = b_matrix * h_inv_bt;
  program.delassus = 0.5 * (program.delassus + program.delassus.transpose()).eval();
  const Eigen::Map<const Eigen::VectorXd> f_bar(state.forces.data(), 3 * k);
  program.y_offset = offset - program.delassus * f_bar - b_matrix * lu.solve(g);
  program.shifted = program.y_offset;
  for (int j = 0; j < k; ++j)
    program.shifted.segment<3>(3 * j) +=
        options_.friction * state.slip[j].norm() * program.normals.col(j);
  return program;
}

// Solves the linearized contact QCQP; on success updates the state's forces and slips.
bool ForwardSimulator::SolveContactForces(const ContactProgram& program,
                                          std::optional<QcqpWarmStart>* warm_start,
                                          ContactState* state) const {
  const int k = static_cast<int>(state->vertices.size());
  // A ~ h²/M is tiny in SI units, while the QCQP's tolerances are relative to max(1, ·):
  // dividing the objective by A's mean diagonal (same minimizer) makes them bite on y.
  const double objective_scale = program.delassus.diagonal().mean();
  CHECK_GT(objective_scale, 0.0);
  StatusOr<QcqpProblem> problem =
      QcqpProblem::Create(QcqpHessian::Dense(program.delassus / objective_scale), program.shifted / objective_scale,
                          program.normals, Eigen::VectorXd::Constant(k, options_.friction));
  CHECK(problem.ok()) << problem.status().message();
  StatusOr<QcqpResult> solved =
      SolveQcqp(problem.value(), options_.qcqp, *warm_start ? &**warm_start : nullptr);
  CHECK(solved.ok()) << solved.status().message();
  if (solved.value().status != QcqpStatus::kSolved) return false;
  *warm_start = QcqpWarmStart::FromResult(solved.value());
  const Eigen::VectorXd& f = solved.value().forces;
  const Eigen::VectorXd y = program.delassus * f + program.y_offset;
  for (int j = 0; j < k; ++j) state->slip[j] = Tangential(y.segment<3>(3 * j), program.normals.col(j));
  state->forces = Eigen::Map<const Eigen::Matrix3Xd>(f.data(), 3, k);
  return true;
}

SimulationStep ForwardSimulator::Step(const StepInput& input, Eigen::VectorXd* p_next) const {
  const auto start = std::chrono::steady_clock::now();
  const double residual_tolerance = options_.residual_tolerance * input.force_scale;
  SimulationStep step;
  auto equations = [&](const ContactState& state) {
    return StepEquations(*model_, weights_, options_.time_step, input.control, input.current,
                         input.previous, state.vertices, state.forces, external_force_);
  };

  // Free motion first, from the constant-velocity guess.
  Eigen::VectorXd& p = *p_next;
  p = 2.0 * input.current - input.previous;
  ContactState state;
  state.forces.resize(3, 0);
  if (!SolveNewton(equations(state), options_.max_newton_iterations, residual_tolerance, &p,
                   &step.newton_iterations, &step.residual)) {
    step.status = StepStatus::kNewtonFailed;
    step.seconds = SecondsSince(start);
    return step;
  }

  // Alternate the contact QCQP at p̄ with Newton on g(·, f) = 0 until p settles.
  std::optional<QcqpWarmStart> warm_start;
  step.status = StepStatus::kConverged;
  for (int iteration = 0; iteration < options_.max_contact_iterations; ++iteration) {
    ContactState next = NextContacts(p, state);
    if (next.vertices.empty()) break;  // Free flight.
    const bool same_set = next.vertices == state.vertices;
    state = std::move(next);
    if (!same_set) warm_start.reset();

    Eigen::VectorXd g;
    Eigen::MatrixXd h;
    equations(state).Evaluate(p, &g, &h);
    const ContactProgram program = Linearize(input, g, h, p, state);
    ++step.contact_iterations;
    if (!SolveContactForces(program, &warm_start, &state)) {
      step.status = StepStatus::kContactSolveFailed;
      break;
    }
    const Eigen::VectorXd p_before = p;
    if (!SolveNewton(equations(state), options_.max_newton_iterations, residual_tolerance, &p,
                     &step.newton_iterations, &step.residual)) {
      step.status = StepStatus::kNewtonFailed;
      break;
    }
    const double change = (p - p_before).lpNorm<Eigen::Infinity>();
    if (same_set && change <= options_.step_tolerance) {
      step.status = StepStatus::kConverged;
      break;
    }
    step.status = StepStatus::kMaxContactIterations;
  }
  step.contacts = state.vertices;
  step.forces = state.forces;
  step.seconds = SecondsSince(start);
  return step;
}

}  // namespace deformplan
