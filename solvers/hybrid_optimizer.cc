#include "solvers/hybrid_optimizer.h"

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include <glog/logging.h>

#include "core/world/contact_set.h"
#include "core/model/frame_rotations.h"
#include "solvers/contact_force_step.h"

namespace deformplan {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// λ_EOM's multiplier at outer iteration k (HybridOptions::continuation_factor).
double ContinuationFactor(const HybridOptions& options, int k) {
  if (k >= options.continuation_iterations) return 1.0;
  return std::pow(options.continuation_factor,
                  1.0 - static_cast<double>(k) / options.continuation_iterations);
}

// Convergence: the cost fell by less than the tolerance over the patience window, all of
// whose iterations ran with the full λ_EOM.
bool ShouldStop(const std::vector<OuterIterationLog>& log, const HybridOptions& options) {
  if (static_cast<int>(log.size()) <= options.patience + options.continuation_iterations)
    return false;
  const double before = log[log.size() - 1 - options.patience].total_cost;
  const double now = log.back().total_cost;
  return before - now <= options.relative_tolerance * before;
}

// Why the state after a phase is unusable: "" when the controller targets and forces are finite
// and no term of the objective (when given) is NaN or Inf.
std::string NonFiniteIn(const PlanState& state, const std::map<PlanTerm, double>* terms) {
  if (!state.dmp_targets.allFinite()) return "the controller's targets are not finite";
  for (size_t i = 0; i < state.forces.size(); ++i)
    if (!state.forces[i].allFinite())
      return "the contact forces of frame " + std::to_string(i) + " are not finite";
  if (terms != nullptr)
    if (const std::optional<PlanTerm> term = FirstNonFiniteTerm(*terms))
      return std::string("the ") + ToString(*term) + " cost is not finite";
  return "";
}

}  // namespace

bool HybridOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (outer_iterations < 1)
    return fail("HybridOptions.outer_iterations = " + std::to_string(outer_iterations) +
                " must be at least 1");
  if (!(relative_tolerance >= 0))
    return fail("HybridOptions.relative_tolerance = " + std::to_string(relative_tolerance) +
                " must be non-negative");
  if (patience < 1)
    return fail("HybridOptions.patience = " + std::to_string(patience) + " must be at least 1");
  if (!(continuation_factor > 0 && continuation_factor <= 1))
    return fail("HybridOptions.continuation_factor = " + std::to_string(continuation_factor) +
                " must be in (0, 1]");
  if (continuation_iterations < 0)
    return fail("HybridOptions.continuation_iterations = " +
                std::to_string(continuation_iterations) + " must be non-negative");
  return lm.IsValid(why) && qcqp.IsValid(why) && controller.IsValid(why);
}

const char* ToString(HybridStatus status) {
  switch (status) {
    case HybridStatus::kStopped: return "stopped";
    case HybridStatus::kConverged: return "converged";
    case HybridStatus::kMaxIterations: return "max_iterations";
    case HybridStatus::kFailed: return "failed";
    case HybridStatus::kNumericalError: return "numerical_error";
  }
  LOG(FATAL) << "unknown HybridStatus " << static_cast<int>(status);
  return "";
}

StatusOr<HybridResult> RunHybridOptimizer(
    const PlanProblem& plan, const HybridOptions& options, const Trajectory& initial,
    const std::function<void(const OuterIterationLog&)>& progress) {
  if (Status inputs = CheckOptimizerInputs(plan, options, initial); !inputs.ok()) return inputs;
  if (Status finite = CheckStartIsFinite(plan, initial); !finite.ok()) return finite;
  const auto start = std::chrono::steady_clock::now();
  // Every step reads its weights from `staged`, whose λ_EOM the continuation sets per
  // iteration (the steps hold references to it).
  PlanProblem staged_problem = plan;
  const PlanProblem& staged = staged_problem;

  HybridResult result;
  result.frames = initial;
  result.frames.col(0) = plan.initial;
  const bool has_contacts = plan.environment != nullptr && !plan.contact_candidates.empty();
  const int num_candidates = static_cast<int>(plan.contact_candidates.size());

  PlanState& state = result.state;
  state.contacts.assign(plan.num_frames, {});
  if (has_contacts)
    state.forces.assign(plan.num_frames, Eigen::Matrix3Xd::Zero(3, num_candidates));
  ContactSet contact_set(plan.num_frames, std::max(num_candidates, 1), plan.contact_set);
  StatusOr<ContactForceStep> force_step = ContactForceStep::Create(staged, options.qcqp);
  if (!force_step.ok()) return force_step.status();
  ControllerStep controller(staged, options.controller);
  const std::unique_ptr<SelfContactSet> self_contacts = MakeSelfContactSet(staged);
  if (has_contacts) {
    contact_set.Update(*plan.environment, CandidatePositions(plan, result.frames), state.forces);
    for (int i = 0; i < plan.num_frames; ++i) state.contacts[i] = contact_set.env_members(i);
  }

  double previous_tau = 0;
  // The controller of the last finite state (ControllerStep keeps W and τ inside).
  Eigen::VectorXd good_parameters = controller.parameters();
  double good_tau = controller.tau();
  for (int k = 0; k < options.outer_iterations; ++k) {
    OuterIterationLog entry;
    entry.iteration = k;
    const auto iteration_start = std::chrono::steady_clock::now();
    staged_problem.eom.eom = plan.eom.eom * ContinuationFactor(options, k);
    if (k < options.continuation_iterations)
      entry.event += "continuation: lambda_EOM x " + std::to_string(ContinuationFactor(options, k)) + "; ";
    // Outside the P-step's solve only: frames rolled near a full turn (initial guess or last
    // P-step) get back a well-conditioned w (core/model/frame_rotations.h).
    ReanchorFrameRotations(plan.model->layout(), 1, &result.frames);
    // The last state whose values are all finite, restored if a phase of this one is not.
    const Trajectory good_frames = result.frames;
    const PlanState good_state = state;
    const auto restore = [&](const std::string& phase, const std::string& why) {
      result.frames = good_frames;
      state = good_state;
      result.dmp_parameters = good_parameters;
      result.tau = good_tau;
      result.status = HybridStatus::kNumericalError;
      result.message = phase + ": " + why + " (iteration " + std::to_string(k + 1) +
                       "); kept the state of the iteration before";
      LOG(WARNING) << result.message;
    };

    // Q and W.
    auto phase = std::chrono::steady_clock::now();
    if (Status s = controller.Step(k, result.frames, state); !s.ok()) {
      result.status = HybridStatus::kFailed;
      result.message = "W-step: " + s.message();
      break;
    }
    state.dmp_targets = controller.targets();
    if (!state.dmp_targets.allFinite() || !std::isfinite(controller.dmp_cost())) {
      restore("W-step", "the controller is not finite");
      break;
    }
    entry.dmp_cost = controller.dmp_cost();
    entry.candidates = controller.num_candidates();
    entry.tau = controller.tau();
    if (k > 0 && entry.tau != 0 && std::abs(entry.tau - previous_tau) > 1e-3 * previous_tau)
      entry.event += "tau changed; ";
    previous_tau = entry.tau;
    entry.seconds_controller = SecondsSince(phase);

    // f_E.
    phase = std::chrono::steady_clock::now();
    if (has_contacts) {
      const ContactForceStepReport report =
          force_step.value().Solve(result.frames, state.dmp_targets, state.contacts, &state.forces);
      entry.qcqp_failures = report.frames_failed;
    }
    entry.seconds_forces = SecondsSince(phase);
    if (const std::string why = NonFiniteIn(state, nullptr); !why.empty()) {
      restore("f_E-step", why);
      break;
    }

    // P.
    phase = std::chrono::steady_clock::now();
    if (self_contacts) {
      // Refit to the current trajectory; the pairs (and their barycentric weights) then stay
      // fixed through this P-step, like the contact sets.
      const auto search = std::chrono::steady_clock::now();
      entry.self_contacts = self_contacts->Update(result.frames);
      state.self_contacts = self_contacts->all_pairs();
      VLOG(1) << "self-contact search: " << entry.self_contacts << " pairs in "
              << SecondsSince(search) << " s";
    }
    {
      PlanObjective objective(staged, state, &result.frames);
      StatusOr<MinimizerSummary> lm = SolveLevenbergMarquardt(options.lm, objective.problem());
      if (!lm.ok()) {
        result.status = HybridStatus::kFailed;
        result.message = "P-step: " + lm.status().message();
        break;
      }
      entry.terms = objective.TermCosts();
    }
    if (const std::string why = NonFiniteIn(state, &entry.terms); !why.empty() ||
        !result.frames.allFinite()) {
      restore("P-step", why.empty() ? "the trajectory is not finite" : why);
      break;
    }
    entry.seconds_trajectory = SecondsSince(phase);
    for (const auto& [term, cost] : entry.terms) entry.total_cost += cost;

    // Contact sets follow the new trajectory.
    if (has_contacts) {
      const ContactSetChange change = contact_set.Update(
          *plan.environment, CandidatePositions(plan, result.frames), state.forces);
      entry.contacts_added = change.added;
      entry.contacts_removed = change.removed;
      if (change.added + change.removed > 0) entry.event += "contacts changed; ";
      for (int i = 0; i < plan.num_frames; ++i) {
        state.contacts[i] = contact_set.env_members(i);
        entry.contacts += static_cast<int>(state.contacts[i].size());
      }
    }
    entry.seconds_total = SecondsSince(iteration_start);
    result.log.push_back(entry);
    if (progress) progress(entry);
    if (options.stop_requested && options.stop_requested()) {
      result.status = HybridStatus::kStopped;
      break;
    }
    if (ShouldStop(result.log, options)) {
      result.status = HybridStatus::kConverged;
      break;
    }
    result.status = HybridStatus::kMaxIterations;
    good_parameters = controller.parameters();
    good_tau = controller.tau();
  }
  // The user's trajectory is continuous in w (core/model/frame_rotations.h).
  UnwrapFrameRotations(plan.model->layout(), &result.frames);
  if (result.status != HybridStatus::kNumericalError) {
    result.dmp_parameters = controller.parameters();
    result.tau = controller.tau();
  }
  result.wall_seconds = SecondsSince(start);
  return result;
}

}  // namespace deformplan
