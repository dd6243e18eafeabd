#include "solvers/hybrid_optimizer.h"

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glog/logging.h>

#include "core/world/contact_set.h"
#include "core/model/frame_rotations.h"
#include "solvers/contact_force_step.h"
#include "solvers/hybrid_convergence.h"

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


// What ended an outer iteration early.
struct PhaseFailure {
  std::string phase;  // "W-step", "f_E-step" or "P-step".
  std::string why;
  bool numerical;  // A non-finite value (the last finite state is restored), not a solver error.
};

// The hybrid loop's state across outer iterations (docs/method.md §5): the staged problem
// whose λ_EOM the continuation sets, the three steps (Q/W, f_E, P), the contact sets and the
// last finite controller. Not movable: the steps hold references to staged_.
class HybridLoop {
 public:
  HybridLoop(const PlanProblem& plan, const HybridOptions& options, const Trajectory& initial)
      : plan_(plan),
        options_(options),
        staged_(plan),
        has_contacts_(plan.environment != nullptr && !plan.contact_candidates.empty()),
        contact_set_(plan.num_frames, std::max(static_cast<int>(plan.contact_candidates.size()), 1),
                     plan.contact_set),
        controller_(staged_, options.controller),
        self_contacts_(MakeSelfContactSet(staged_)) {
    result_.frames = initial;
    result_.frames.col(0) = plan.initial;
    good_parameters_ = controller_.parameters();
    good_tau_ = controller_.tau();
  }
  HybridLoop(const HybridLoop&) = delete;
  HybridLoop& operator=(const HybridLoop&) = delete;

  // The f_E step's solver, and the contact sets of the initial trajectory.
  Status Init() {
    StatusOr<ContactForceStep> force_step = ContactForceStep::Create(staged_, options_.qcqp);
    if (!force_step.ok()) return force_step.status();
    force_step_.emplace(std::move(force_step).value());
    PlanState& state = result_.state;
    state.contacts.assign(plan_.num_frames, {});
    if (has_contacts_) {
      state.forces.assign(plan_.num_frames,
                          Eigen::Matrix3Xd::Zero(3, plan_.contact_candidates.size()));
      UpdateContacts();
    }
    return Status::Ok();
  }

  // Outer iteration k; false when the loop is to end (result's status says why).
  bool Iterate(int k, const std::function<void(const OuterIterationLog&)>& progress) {
    OuterIterationLog entry;
    entry.iteration = k;
    const auto iteration_start = std::chrono::steady_clock::now();
    staged_.eom.eom = plan_.eom.eom * ContinuationFactor(options_, k);
    if (k < options_.continuation_iterations)
      entry.event += "continuation: lambda_EOM x " +
                     std::to_string(ContinuationFactor(options_, k)) + "; ";
    staged_.touch_distance = options_.touch.DistanceAt(plan_.touch_distance, k);
    if (Narrows() && k < options_.touch.iterations)
      entry.event += "touch distance " + std::to_string(staged_.touch_distance) + " m; ";
    // Outside the P-step's solve only: frames rolled near a full turn (initial guess or last
    // P-step) get back a well-conditioned w (core/model/frame_rotations.h).
    ReanchorFrameRotations(plan_.model->layout(), 1, &result_.frames);
    // The last state whose values are all finite, restored if a phase of this one is not.
    const Trajectory good_frames = result_.frames;
    const PlanState good_state = result_.state;

    std::optional<PhaseFailure> failure = ControllerPhase(k, &entry);
    if (!failure) failure = ForcePhase(&entry);
    if (!failure) failure = TrajectoryPhase(&entry);
    if (failure) {
      if (failure->numerical) {
        result_.frames = good_frames;
        result_.state = good_state;
        result_.dmp_parameters = good_parameters_;
        result_.tau = good_tau_;
        result_.status = HybridStatus::kNumericalError;
        result_.message = failure->phase + ": " + failure->why + " (iteration " +
                          std::to_string(k + 1) + "); kept the state of the iteration before";
        LOG(WARNING) << result_.message;
      } else {
        result_.status = HybridStatus::kFailed;
        result_.message = failure->phase + ": " + failure->why;
      }
      return false;
    }

    // Contact sets follow the new trajectory.
    if (has_contacts_) {
      const ContactSetChange change = UpdateContacts();
      entry.contacts_added = change.added;
      entry.contacts_removed = change.removed;
      if (change.added + change.removed > 0) entry.event += "contacts changed; ";
      for (const std::vector<int>& frame : result_.state.contacts)
        entry.contacts += static_cast<int>(frame.size());
    }
    entry.seconds_total = SecondsSince(iteration_start);
    result_.log.push_back(entry);
    if (progress) progress(entry);
    good_parameters_ = controller_.parameters();
    good_tau_ = controller_.tau();
    const bool stop = options_.stop_requested && options_.stop_requested();
    const bool due = options_.checkpoint_every > 0 && (k + 1) % options_.checkpoint_every == 0;
    if (options_.checkpoint && (stop || due)) {
      if (Status written = options_.checkpoint(Checkpoint()); !written.ok()) {
        result_.status = HybridStatus::kFailed;
        result_.message = "checkpoint: " + written.message();
        return false;
      }
    }
    if (stop) {
      result_.status = HybridStatus::kInterrupted;
      return false;
    }
    return Continues();
  }

  // The state after the last outer iteration, for HybridOptions::checkpoint.
  HybridCheckpoint Checkpoint() const {
    HybridCheckpoint checkpoint;
    checkpoint.next_iteration = static_cast<int>(result_.log.size());
    checkpoint.frames = result_.frames;
    checkpoint.state = result_.state;
    checkpoint.state.self_contacts.clear();
    checkpoint.controller = controller_.SaveState();
    if (force_step_) checkpoint.warm_starts = force_step_->warm_starts();
    checkpoint.log = result_.log;
    checkpoint.wall_seconds = prior_seconds_ + SecondsSince(start_);
    return checkpoint;
  }

  // Continues from a checkpoint (after Init): the state as Checkpoint() made it, then the
  // stopping rule as the iteration that wrote it applied it. False, with the status, when the
  // run had already ended there.
  StatusOr<bool> Restore(const HybridCheckpoint& checkpoint) {
    if (checkpoint.frames.rows() != result_.frames.rows() ||
        checkpoint.frames.cols() != result_.frames.cols())
      return Status::Error("a trajectory of another size");
    if (static_cast<int>(checkpoint.log.size()) != checkpoint.next_iteration)
      return Status::Error("the log does not end at the checkpoint's iteration");
    if (checkpoint.state.contacts.size() != result_.state.contacts.size() ||
        checkpoint.state.forces.size() != result_.state.forces.size())
      return Status::Error("contact sets or forces for another number of frames");
    for (const Eigen::Matrix3Xd& forces : checkpoint.state.forces)
      if (forces.cols() != static_cast<int>(plan_.contact_candidates.size()))
        return Status::Error("contact forces for another number of candidates");
    if (Status s = controller_.RestoreState(checkpoint.controller); !s.ok())
      return Status::Error("a controller that does not fit this plan (" + s.message() + ")");
    if (controller_.targets() != checkpoint.state.dmp_targets)
      return Status::Error("controller targets that do not follow from its W");
    if (has_contacts_)
      if (Status s = contact_set_.Restore(checkpoint.state.contacts); !s.ok())
        return Status::Error("contact sets that do not fit this plan (" + s.message() + ")");
    result_.frames = checkpoint.frames;
    result_.state = checkpoint.state;
    result_.log = checkpoint.log;
    if (force_step_) force_step_->RestoreWarmStarts(checkpoint.warm_starts);
    previous_tau_ = checkpoint.log.empty() ? 0.0 : checkpoint.log.back().tau;
    good_parameters_ = controller_.parameters();
    good_tau_ = controller_.tau();
    prior_seconds_ = checkpoint.wall_seconds;
    return checkpoint.log.empty() || Continues();
  }

  HybridResult Finish() {
    if (result_.status != HybridStatus::kFailed &&
        result_.status != HybridStatus::kNumericalError)
      CloseForces();
    // The user's trajectory is continuous in w (core/model/frame_rotations.h).
    UnwrapFrameRotations(plan_.model->layout(), &result_.frames);
    if (result_.status != HybridStatus::kNumericalError) {
      result_.dmp_parameters = controller_.parameters();
      result_.tau = controller_.tau();
    }
    result_.wall_seconds = prior_seconds_ + SecondsSince(start_);
    return std::move(result_);
  }

 private:
  // The stopping rule after a logged iteration: false (converged) or on to the next one.
  bool Continues() {
    if (HybridCostConverged(result_.log, options_, Narrows())) {
      result_.status = HybridStatus::kConverged;
      return false;
    }
    result_.status = HybridStatus::kMaxIterations;
    return true;
  }

  // Q and W: the controller's targets D(t_i; W) for the current trajectory and forces.
  std::optional<PhaseFailure> ControllerPhase(int k, OuterIterationLog* entry) {
    const auto phase = std::chrono::steady_clock::now();
    PlanState& state = result_.state;
    if (Status s = controller_.Step(k, result_.frames, state); !s.ok())
      return PhaseFailure{"W-step", s.message(), false};
    state.dmp_targets = controller_.targets();
    if (!state.dmp_targets.allFinite() || !std::isfinite(controller_.dmp_cost()))
      return PhaseFailure{"W-step", "the controller is not finite", true};
    entry->dmp_cost = controller_.dmp_cost();
    entry->candidates = controller_.num_candidates();
    entry->tau = controller_.tau();
    if (k > 0 && entry->tau != 0 && std::abs(entry->tau - previous_tau_) > 1e-3 * previous_tau_)
      entry->event += "tau changed; ";
    previous_tau_ = entry->tau;
    entry->seconds_controller = SecondsSince(phase);
    return std::nullopt;
  }

  // f_E: the per-frame QCQPs for the contact forces.
  std::optional<PhaseFailure> ForcePhase(OuterIterationLog* entry) {
    const auto phase = std::chrono::steady_clock::now();
    PlanState& state = result_.state;
    if (has_contacts_) {
      const ContactForceStepReport report =
          force_step_->Solve(result_.frames, state.dmp_targets, state.contacts, &state.forces);
      entry->qcqp_failures = report.frames_failed;
    }
    entry->seconds_forces = SecondsSince(phase);
    if (const std::string why = NonFiniteIn(state, nullptr); !why.empty())
      return PhaseFailure{"f_E-step", why, true};
    return std::nullopt;
  }

  // P: Levenberg–Marquardt on the trajectory with the controller and forces held.
  std::optional<PhaseFailure> TrajectoryPhase(OuterIterationLog* entry) {
    const auto phase = std::chrono::steady_clock::now();
    PlanState& state = result_.state;
    if (self_contacts_) {
      // Refit to the current trajectory; the pairs (and their barycentric weights) then stay
      // fixed through this P-step, like the contact sets.
      const auto search = std::chrono::steady_clock::now();
      entry->self_contacts = self_contacts_->Update(result_.frames);
      state.self_contacts = self_contacts_->all_pairs();
      VLOG(1) << "self-contact search: " << entry->self_contacts << " pairs in "
              << SecondsSince(search) << " s";
    }
    {
      PlanObjective objective(staged_, state, &result_.frames);
      StatusOr<MinimizerSummary> lm = SolveLevenbergMarquardt(options_.lm, objective.problem());
      if (!lm.ok()) return PhaseFailure{"P-step", lm.status().message(), false};
      entry->terms = objective.TermCosts();
    }
    if (const std::string why = NonFiniteIn(state, &entry->terms); !why.empty())
      return PhaseFailure{"P-step", why, true};
    if (!result_.frames.allFinite())
      return PhaseFailure{"P-step", "the trajectory is not finite", true};
    entry->seconds_trajectory = SecondsSince(phase);
    for (const auto& [term, cost] : entry->terms) entry->total_cost += cost;
    return std::nullopt;
  }

  // The closing f_E-step (solvers/touch_continuation.h): the last P-step moved the frames under
  // forces solved for the frames before it, so the forces are solved once more, at the final
  // touch distance, for the frames returned; the last log entry's costs are re-evaluated so
  // that they describe the state returned. A failure keeps the state as it is.
  void CloseForces() {
    if (!Narrows() || result_.log.empty()) return;
    PlanState& state = result_.state;
    const PlanState before = state;
    staged_.touch_distance =
        options_.touch.DistanceAt(plan_.touch_distance, options_.touch.iterations);
    OuterIterationLog closing;  // Its timings are not logged.
    std::map<PlanTerm, double> terms;
    if (!ForcePhase(&closing)) {
      Trajectory frames = result_.frames;
      PlanObjective objective(staged_, state, &frames);
      terms = objective.TermCosts();
    }
    if (terms.empty() || !NonFiniteIn(state, &terms).empty()) {
      state = before;
      return;
    }
    OuterIterationLog& last = result_.log.back();
    last.terms = std::move(terms);
    last.total_cost = 0;
    for (const auto& [term, cost] : last.terms) last.total_cost += cost;
    last.event += "closing f_E-step; ";
  }

  // The touch continuation is on (contacts, and a final distance below the start).
  bool Narrows() const { return has_contacts_ && options_.touch.Narrows(plan_.touch_distance); }

  ContactSetChange UpdateContacts() {
    PlanState& state = result_.state;
    const ContactSetChange change = contact_set_.Update(
        *plan_.environment, CandidatePositions(plan_, result_.frames), state.forces);
    for (int i = 0; i < plan_.num_frames; ++i) state.contacts[i] = contact_set_.env_members(i);
    return change;
  }

  const PlanProblem& plan_;
  const HybridOptions& options_;
  // Every step reads its weights from here (they hold references to it).
  PlanProblem staged_;
  const bool has_contacts_;
  HybridResult result_;
  ContactSet contact_set_;
  std::optional<ContactForceStep> force_step_;
  ControllerStep controller_;
  const std::unique_ptr<SelfContactSet> self_contacts_;
  double previous_tau_ = 0;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double prior_seconds_ = 0;  // Wall time before the checkpoint this run continues from.
  // The controller of the last finite state (ControllerStep keeps W and τ inside).
  Eigen::VectorXd good_parameters_;
  double good_tau_ = 0;
};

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
  if (checkpoint_every < 0)
    return fail("HybridOptions.checkpoint_every = " + std::to_string(checkpoint_every) +
                " must be non-negative");
  return touch.IsValid(why) && lm.IsValid(why) && qcqp.IsValid(why) && controller.IsValid(why);
}

const char* ToString(HybridStatus status) {
  switch (status) {
    case HybridStatus::kInterrupted: return "interrupted";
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
  HybridLoop loop(plan, options, initial);
  if (Status init = loop.Init(); !init.ok()) return init;
  int first = 0;
  if (options.resume != nullptr) {
    StatusOr<bool> continues = loop.Restore(*options.resume);
    if (!continues.ok()) return Status::Error("the checkpoint has " + continues.status().message());
    first = continues.value() ? options.resume->next_iteration : options.outer_iterations;
  }
  for (int k = first; k < options.outer_iterations; ++k)
    if (!loop.Iterate(k, progress)) break;
  return loop.Finish();
}

}  // namespace deformplan
