#include "solvers/forward_simulator.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

#include <Eigen/LU>

#include "solvers/modified_hessian.h"

namespace deformplan {
namespace {

constexpr double kArmijo = 1e-4;           // Sufficient decrease of the line search.
constexpr double kShortestStep = 1.0 / 1024;  // A shorter line-search step means a stall.
// Rounding slack of the line search, relative to the magnitude of E's terms: near the
// solution the predicted decrease falls below E's rounding error, and a test without slack
// would reject the steps that finish the job.
// The residual tolerance is at least this many times StepPotential::rounding_force.
constexpr double kRoundingFactor = 100;
constexpr double kEnergyRounding = 64 * std::numeric_limits<double>::epsilon();

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Eigen::VectorXd Gather(const Eigen::VectorXd& x, const std::vector<int>& indices) {
  Eigen::VectorXd out(indices.size());
  for (size_t k = 0; k < indices.size(); ++k) out[k] = x[indices[k]];
  return out;
}

Eigen::MatrixXd Gather(const Eigen::MatrixXd& x, const std::vector<int>& indices) {
  const int m = static_cast<int>(indices.size());
  Eigen::MatrixXd out(m, m);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) out(a, b) = x(indices[a], indices[b]);
  return out;
}

// The Newton direction for the system J d = rhs. The drag makes the Jacobian J unsymmetric,
// and the symmetrized H̃ then converges only linearly: J's own solution is taken when it is a
// descent direction for the line search's merit (whose gradient is −rhs), that is when
// rhsᵀ d > 0; otherwise, and always for an indefinite J (H̃ modified), the H̃ one.
Eigen::VectorXd Direction(const Eigen::MatrixXd& jacobian, const ModifiedHessian& modified,
                          const Eigen::VectorXd& rhs) {
  const bool symmetric = (jacobian - jacobian.transpose()).norm() == 0;
  if (!symmetric && !modified.modified()) {
    const Eigen::VectorXd exact = jacobian.partialPivLu().solve(rhs);
    if (exact.allFinite() && rhs.dot(exact) > 0) return exact;
  }
  return modified.Solve(rhs);
}

}  // namespace

// The state of the motion at the start of a (sub)step: p_i, and p_{i−1} such that
// (p_i − p_{i−1}) / h is the velocity for that (sub)step's h.
struct ForwardSimulator::Motion {
  Eigen::VectorXd current;
  Eigen::VectorXd previous;
};

// The outcome of one unsplit (sub)step.
struct ForwardSimulator::Attempt {
  bool converged = false;
  bool finite = true;
  Eigen::VectorXd p;  // The last iterate.
  StepContactState contacts;
  int iterations = 0;
  double residual = 0;  // |g|∞ / F at the last iterate.
};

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
  if (max_newton_iterations < 1)
    return fail("max_newton_iterations", max_newton_iterations, ">= 1");
  if (!(residual_tolerance > 0 && residual_tolerance < 1))
    return fail("residual_tolerance", residual_tolerance, "in (0, 1)");
  if (!(contact_tolerance >= residual_tolerance && contact_tolerance < 1))
    return fail("contact_tolerance", contact_tolerance, "in [residual_tolerance, 1)");
  if (max_halvings < 0) return fail("max_halvings", max_halvings, ">= 0");
  if (!(contact_regularization >= 0 && contact_regularization <= 1e-3))
    return fail("contact_regularization", contact_regularization, "in [0, 1e-3]");
  if (max_shift_iterations < 1) return fail("max_shift_iterations", max_shift_iterations, ">= 1");
  if (shift_memory < 1) return fail("shift_memory", shift_memory, ">= 1");
  if (contact_dual_iterations < 0)
    return fail("contact_dual_iterations", contact_dual_iterations, ">= 0");
  if (!(contact_dual_tolerance > 0 && contact_dual_tolerance <= 1))
    return fail("contact_dual_tolerance", contact_dual_tolerance, "in (0, 1]");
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
    case StepStatus::kConvergedWithSubsteps:
      return "ConvergedWithSubsteps";
    case StepStatus::kNotConverged:
      return "NotConverged";
    case StepStatus::kDiverged:
      return "Diverged";
  }
  LOG(FATAL) << "unknown StepStatus " << static_cast<int>(status);
  return "";
}

bool ForwardSimulationResult::AllConverged() const {
  return std::all_of(steps.begin(), steps.end(), [](const SimulationStep& s) {
    return s.status == StepStatus::kConverged || s.status == StepStatus::kConvergedWithSubsteps;
  });
}

std::map<std::string, int> ForwardSimulationResult::StatusCounts() const {
  std::map<std::string, int> counts;
  for (const SimulationStep& s : steps) ++counts[ToString(s.status)];
  return counts;
}

std::string ForwardSimulationResult::BriefReport() const {
  double iterations = 0, solves = 0, qcqp_solves = 0, max_seconds = 0;
  for (const SimulationStep& s : steps) {
    iterations += s.newton_iterations;
    solves += s.contact_solves;
    qcqp_solves += s.qcqp_solves;
    max_seconds = std::max(max_seconds, s.seconds);
  }
  const double num_steps = std::max<double>(1.0, static_cast<double>(steps.size()));
  std::ostringstream out;
  out << steps.size() << " steps (";
  bool first = true;
  for (const auto& [name, count] : StatusCounts()) {
    out << (first ? "" : ", ") << count << " " << name;
    first = false;
  }
  out << "), " << iterations / num_steps << " Newton iterations and " << solves / num_steps
      << " contact solves per step (" << qcqp_solves / num_steps << " by the QCQP), wall time " << 1e3 * seconds / num_steps << " ms/step mean, "
      << 1e3 * max_seconds << " ms max";
  return out.str();
}

StatusOr<ForwardSimulator> ForwardSimulator::Create(const ReducedModel& model,
                                                    const Environment& environment,
                                                    const ForwardSimulationOptions& options,
                                                    SimulationCoupling coupling) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  const auto vertex_error = [&](const char* what, int v) {
    return Status::Error(std::string("ForwardSimulator: ") + what + " " + std::to_string(v) +
                         " is not a vertex index in [0, " + std::to_string(model.num_vertices()) +
                         ")");
  };
  for (int v : coupling.contact_candidates)
    if (v < 0 || v >= model.num_vertices()) return vertex_error("contact candidate", v);
  for (int v : coupling.kinetic.vertices)
    if (v < 0 || v >= model.num_vertices()) return vertex_error("kinetic vertex", v);
  if (coupling.kinetic.weights.size() != static_cast<int>(coupling.kinetic.vertices.size()) ||
      (coupling.kinetic.weights.array() <= 0).any())
    return Status::Error("ForwardSimulator: the kinetic sum needs one positive weight per "
                         "vertex (" + std::to_string(coupling.kinetic.vertices.size()) +
                         " vertices, " + std::to_string(coupling.kinetic.weights.size()) +
                         " weights)");
  for (size_t k = 0; k < coupling.fixed_coordinates.size(); ++k) {
    const int c = coupling.fixed_coordinates[k];
    if (c < 0 || c >= model.dof() || (k > 0 && c <= coupling.fixed_coordinates[k - 1]))
      return Status::Error("ForwardSimulator: fixed coordinate " + std::to_string(c) +
                           " is not ascending in [0, " + std::to_string(model.dof()) + ")");
  }
  return ForwardSimulator(model, environment, options, std::move(coupling));
}

ForwardSimulator::ForwardSimulator(const ReducedModel& model, const Environment& environment,
                                   const ForwardSimulationOptions& options,
                                   SimulationCoupling coupling)
    : model_(&model),
      environment_(&environment),
      options_(options),
      coupling_(std::move(coupling)) {
  std::vector<int> all(model.num_vertices());
  std::iota(all.begin(), all.end(), 0);
  if (coupling_.kinetic.vertices.empty()) {
    coupling_.kinetic.vertices = all;
    coupling_.kinetic.weights = Eigen::VectorXd::Ones(model.num_vertices());
  }
  if (coupling_.contact_candidates.empty()) coupling_.contact_candidates = all;
  for (int c = 0; c < model.dof(); ++c)
    if (!std::binary_search(coupling_.fixed_coordinates.begin(),
                            coupling_.fixed_coordinates.end(), c))
      free_.push_back(c);
  contact_model_.model = &model;
  contact_model_.environment = &environment;
  contact_model_.candidates = coupling_.contact_candidates;
  contact_model_.friction = options.friction;
  contact_model_.distance = options.contact_distance;
  contact_model_.regularization = options.contact_regularization;
  contact_model_.max_shift_iterations = options.max_shift_iterations;
  contact_model_.shift_memory = options.shift_memory;
  contact_model_.dual_iterations = options.contact_dual_iterations;
  contact_model_.dual_tolerance = options.contact_dual_tolerance;
  contact_model_.qcqp = options.qcqp;
  external_forces_.push_back(coupling_.external_force);
  for (int level = 1; level <= options.max_halvings && coupling_.external_force; ++level) {
    owned_forces_.push_back(
        coupling_.external_force->WithTimeStep(options.time_step / std::pow(2.0, level)));
    external_forces_.push_back(owned_forces_.back().get());
  }
}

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
  const Eigen::VectorXd probe = controller(0.0);
  if (probe.size() != model_->num_modes())
    return Status::Error("ForwardSimulator::Run: the controller returned " +
                         std::to_string(probe.size()) + " values; the model has r = " +
                         std::to_string(model_->num_modes()));
  // |g| from the gravity part of ∇P: ∂P/∂c = −M g.
  Eigen::VectorXd gradient;
  model_->Potential(p_0, &gradient, nullptr);
  const double gravity = gradient.segment<3>(model_->layout().c()).norm() / model_->total_mass();

  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  ForwardSimulationResult result;
  std::vector<Eigen::VectorXd> frames = {p_0};
  Motion motion{p_0, p_previous};
  for (int i = 0; i < num_steps; ++i) {
    const auto step_start = std::chrono::steady_clock::now();
    SimulationStep step;
    motion = Advance(motion, controller, i * options_.time_step, gravity, 0, &step);
    step.seconds = SecondsSince(step_start);
    const bool diverged = step.status == StepStatus::kDiverged;
    result.steps.push_back(std::move(step));
    if (diverged) {
      LOG(WARNING) << "ForwardSimulator: step " << i << " diverged (non-finite configuration); "
                   << "the simulation stops after " << i << " steps";
      break;
    }
    frames.push_back(motion.current);
  }
  result.trajectory.resize(n, static_cast<Eigen::Index>(frames.size()));
  for (size_t k = 0; k < frames.size(); ++k) result.trajectory.col(k) = frames[k];
  result.seconds = SecondsSince(start);
  result.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return result;
}

ForwardSimulator::Motion ForwardSimulator::Advance(const Motion& motion,
                                                   const Controller& controller, double t,
                                                   double gravity, int level,
                                                   SimulationStep* step) const {
  const Eigen::VectorXd control = controller(t);
  CHECK_EQ(control.size(), model_->num_modes()) << "the controller's output at t = " << t;
  const double force_scale = model_->total_mass() * std::max(gravity, 1.0) + control.norm();
  Attempt attempt = Solve(motion, control, force_scale, level);
  step->newton_iterations += attempt.iterations;
  step->contact_solves += attempt.contacts.solves;
  step->qcqp_solves += attempt.contacts.qcqp_solves;
  if (!attempt.finite) {
    step->status = StepStatus::kDiverged;
    return motion;
  }
  if (attempt.converged || level == options_.max_halvings) {
    step->status = attempt.converged
                       ? (level == 0 ? StepStatus::kConverged : StepStatus::kConvergedWithSubsteps)
                       : StepStatus::kNotConverged;
    step->halvings = std::max(step->halvings, level);
    step->contacts = attempt.contacts.held.vertices;
    step->forces = attempt.contacts.held.forces;
    step->residual = attempt.residual;
    return Motion{attempt.p, motion.current};
  }
  // Two steps of half the length, at the same velocity: p_{i−1} halfway back.
  const double half = options_.time_step / std::pow(2.0, level + 1);
  const Motion start{motion.current, 0.5 * (motion.current + motion.previous)};
  const Motion middle = Advance(start, controller, t, gravity, level + 1, step);
  if (step->status == StepStatus::kDiverged) return motion;
  const StepStatus first_half = step->status;
  const Motion end = Advance(middle, controller, t + half, gravity, level + 1, step);
  if (step->status == StepStatus::kDiverged) return motion;
  if (first_half == StepStatus::kNotConverged) step->status = StepStatus::kNotConverged;
  // Back to this level's h: the same end velocity (end − previous) / h.
  return Motion{end.current, end.current - 2.0 * (end.current - end.previous)};
}

ForwardSimulator::Attempt ForwardSimulator::Solve(const Motion& motion,
                                                  const Eigen::VectorXd& control,
                                                  double force_scale, int level) const {
  const double h = options_.time_step / std::pow(2.0, level);
  const GeneralizedForce* external = external_forces_[std::min<size_t>(
      level, external_forces_.size() - 1)];
  const StepPotential potential(*model_, coupling_.kinetic, h, control, motion.current,
                                motion.previous, external);
  // Relative to the step's force scale, but never below what rounding allows at this h.
  const double tolerance = std::max(options_.residual_tolerance * force_scale,
                                    kRoundingFactor * potential.rounding_force());
  const bool has_world = environment_->has_ground() || environment_->num_meshes() > 0;

  Attempt attempt;
  Eigen::VectorXd& p = attempt.p;
  p = 2.0 * motion.current - motion.previous;  // Constant velocity.
  for (int c : coupling_.fixed_coordinates) p[c] = motion.current[c];
  attempt.contacts.held.forces.resize(3, 0);
  Eigen::VectorXd g, force_change, q_0;  // q_0: Q at the iterate.
  Eigen::MatrixXd hessian;
  // The line search's full step, linearized (see there); its g, H and Q are this iteration's
  // when it was taken and the contact set has not grown since.
  Eigen::VectorXd trial_g, trial_q;
  Eigen::MatrixXd trial_hessian;
  bool linearized = false;
  for (; attempt.iterations < options_.max_newton_iterations; ++attempt.iterations) {
    const size_t contacts_before = attempt.contacts.held.vertices.size();
    if (has_world) GrowContacts(contact_model_, p, motion.current, &attempt.contacts);
    const bool same_set = attempt.contacts.held.vertices.size() == contacts_before;
    if (linearized && same_set) {
      g.swap(trial_g);
      hessian.swap(trial_hessian);
      q_0.swap(trial_q);
    } else {
      potential.Gradient(p, attempt.contacts.held, &g, &hessian, &q_0);
    }
    linearized = false;
    if (!g.allFinite() || !hessian.allFinite()) {
      attempt.finite = false;
      return attempt;
    }
    const Eigen::VectorXd g_free = Gather(g, free_);
    const Eigen::MatrixXd hessian_free = Gather(hessian, free_);
    const ModifiedHessian newton(hessian_free, attempt.contacts.held.vertices.empty()
                                                   ? HessianModification::kShift
                                                   : HessianModification::kFlip);
    Eigen::VectorXd rhs = -g_free;
    double change = 0;
    if (!attempt.contacts.held.vertices.empty()) {
      if (SolveStepContacts(contact_model_, p, free_, g_free, newton,
                            options_.contact_tolerance * force_scale, &attempt.contacts,
                            &force_change) != QcqpStatus::kSolved)
        return attempt;  // Not converged: the caller halves the step.
      rhs += force_change;
      change = force_change.lpNorm<Eigen::Infinity>();
    }
    attempt.residual = g_free.lpNorm<Eigen::Infinity>() / force_scale;
    VLOG(2) << "level " << level << " iteration " << attempt.iterations << ": |g|/F "
            << attempt.residual << ", |B^T df|/F " << change / force_scale << ", contacts "
            << attempt.contacts.held.vertices.size() << (same_set ? "" : " (grew)")
            << (newton.modified() ? ", Hessian modified" : "");
    if (g_free.lpNorm<Eigen::Infinity>() <= tolerance &&
        change <= options_.contact_tolerance * force_scale && same_set) {
      attempt.converged = true;
      return attempt;
    }

    // Armijo backtracking on E with the new forces held, plus the drag's work along the
    // segment (trapezoidal): its slope at 0 is −rhsᵀ d, negative for d = H̃⁻¹ rhs, so a short
    // enough step always decreases it.
    const Eigen::VectorXd d_free = Direction(hessian_free, newton, rhs);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(p.size());
    for (size_t k = 0; k < free_.size(); ++k) d[free_[k]] = d_free[k];
    const double slope = -rhs.dot(d_free);
    double magnitude = 0;
    const double e_0 = potential.Energy(p, attempt.contacts.held, &magnitude);
    double alpha = 1.0;
    // Below the rounding of E the test cannot tell; near the solution Newton's full step is
    // then taken (the residual test above decides convergence).
    const double slack = kEnergyRounding * magnitude;
    for (; -slope > slack; alpha *= 0.5) {
      if (alpha < kShortestStep) return attempt;  // A stall: the caller halves the step.
      const Eigen::VectorXd trial = p + alpha * d;
      // The full step is taken in most iterations, and the next one linearizes at it with
      // the same held forces: its g, H and Q are computed here once (Q is needed for the
      // work anyway, and on a swimmer it costs as much as the rest of the linearization).
      linearized = alpha == 1.0;
      if (linearized) potential.Gradient(trial, attempt.contacts.held, &trial_g, &trial_hessian,
                                         &trial_q);
      const Eigen::VectorXd q_trial = linearized ? trial_q : potential.ExternalForce(trial);
      const double work = 0.5 * alpha * (q_0 + q_trial).dot(d);
      const double merit = potential.Energy(trial, attempt.contacts.held, nullptr) - work;
      if (std::isfinite(merit) &&
          merit <= e_0 + kArmijo * alpha * slope + slack)
        break;
      linearized = false;
    }
    p += alpha * d;
  }
  return attempt;
}

}  // namespace deformplan
