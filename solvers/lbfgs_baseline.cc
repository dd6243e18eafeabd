#include "solvers/lbfgs_baseline.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/world/contact_set.h"
#include "solvers/joint_plan_function.h"

namespace deformplan {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The contact variables of JointPlanFunction: members with their cone frames, and their θ.
struct ContactVariables {
  JointContacts contacts;
  ForceParameters theta;
};

// The variables after a contact-set update: retained members keep their frame and θ; members
// that entered get the normal at their closest point and the loaded start of
// LbfgsBaselineOptions::initial_support.
ContactVariables FollowContactSet(const PlanProblem& plan, const ContactSet& set,
                                  const Trajectory& frames, const ContactVariables& previous,
                                  double initial_support) {
  const int t = plan.num_frames;
  ContactVariables next;
  next.contacts.members.resize(t);
  next.contacts.frames.resize(t);
  next.theta.resize(t);
  for (int i = 0; i < t; ++i) {
    const std::vector<int>& members = set.env_members(i);
    const std::vector<int>* before =
        previous.contacts.members.empty() ? nullptr : &previous.contacts.members[i];
    next.contacts.members[i] = members;
    next.theta[i].resize(3, members.size());
    const Eigen::Vector3d start = NormalForceParameters(initial_support * plan.eom.force_scale /
                                                        std::max<size_t>(members.size(), 1));
    for (size_t k = 0; k < members.size(); ++k) {
      if (before != nullptr) {
        const auto it = std::lower_bound(before->begin(), before->end(), members[k]);
        if (it != before->end() && *it == members[k]) {  // Retained: members are sorted.
          const size_t old = it - before->begin();
          next.contacts.frames[i].push_back(previous.contacts.frames[i][old]);
          next.theta[i].col(k) = previous.theta[i].col(old);
          continue;
        }
      }
      VertexEvaluation eval;
      plan.model->EvaluateVertices(frames.col(i + 1), {plan.contact_candidates[members[k]]},
                                   Derivatives::kNone, &eval);
      const std::optional<EnvironmentPoint> nearest =
          plan.environment->Query(eval.positions.col(0));
      CHECK(nearest.has_value()) << "a contact entered the set of an empty environment";
      next.contacts.frames[i].push_back(MakeContactFrame(nearest->normal, plan.friction));
      next.theta[i].col(k) = start;
    }
  }
  return next;
}

// The contact set of the starting frames (no forces yet) and its variables; empty without
// contacts.
ContactVariables StartingContacts(const PlanProblem& plan, const LbfgsBaselineOptions& options,
                                  const Trajectory& frames, bool has_contacts,
                                  ContactSet* contact_set) {
  ContactVariables variables;
  variables.contacts.members.assign(plan.num_frames, {});
  variables.contacts.frames.assign(plan.num_frames, {});
  variables.theta.assign(plan.num_frames, Eigen::Matrix3Xd(3, 0));
  if (!has_contacts) return variables;
  const int num_candidates = static_cast<int>(plan.contact_candidates.size());
  contact_set->Update(*plan.environment, CandidatePositions(plan, frames),
                      ContactForces(plan.num_frames, Eigen::Matrix3Xd::Zero(3, num_candidates)));
  return FollowContactSet(plan, *contact_set, frames, {}, options.initial_support);
}

// One L-BFGS iteration as a row of the log (the caller numbers it and adds restart events).
OuterIterationLog LogEntry(const JointPlanFunction& function, const Dmp& dmp,
                           const LbfgsIteration& step, const Eigen::VectorXd& at, int contacts) {
  OuterIterationLog entry;
  entry.total_cost = step.cost;
  entry.terms = function.TermCosts(at.data());
  entry.dmp_cost = function.DmpCost(at.data());
  entry.contacts = contacts;
  entry.tau = dmp.periodic() ? dmp.Tau(function.DmpParameters(at.data())) : 0.0;
  entry.seconds_total = step.seconds;
  return entry;
}

int CountContacts(const JointContacts& contacts) {
  int count = 0;
  for (const std::vector<int>& members : contacts.members) count += static_cast<int>(members.size());
  return count;
}

// The observer of one L-BFGS run between contact-set updates: logs each iteration, numbered
// after all runs before (`iterations`), and tags the first row of a restarted run with the
// contact-set change that restarted it.
LbfgsObserver RunObserver(const JointPlanFunction& function, const Dmp& dmp,
                          const JointContacts& contacts, const ContactSetChange& change,
                          const std::function<void(const OuterIterationLog&)>& progress,
                          int* iterations, LbfgsBaselineResult* result) {
  const int num_contacts = CountContacts(contacts);
  return [&function, &dmp, change, &progress, iterations, result, num_contacts,
          first_of_run = true](const LbfgsIteration& step, const Eigen::VectorXd& at) mutable {
    if (step.iteration == 0) {
      if (result->restarts == 0) result->initial_cost = step.cost;
      return;
    }
    OuterIterationLog entry = LogEntry(function, dmp, step, at, num_contacts);
    entry.iteration = (*iterations)++;
    if (first_of_run && result->restarts > 0) {
      entry.contacts_added = change.added;
      entry.contacts_removed = change.removed;
      entry.event = change.added + change.removed > 0 ? "contacts changed; L-BFGS restarted; "
                                                      : "L-BFGS restarted; ";
    }
    first_of_run = false;
    result->gradient_max_norm = step.gradient_max_norm;
    result->log.push_back(entry);
    if (progress) progress(entry);
  };
}

// Stop after an L-BFGS run when it converged or stalled and the contact sets stayed.
bool ShouldStop(MinimizerStatus run, bool contacts_changed) {
  return !contacts_changed && (IsConverged(run) || run == MinimizerStatus::kLineSearchFailure);
}

}  // namespace

bool LbfgsBaselineOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (max_iterations < 1)
    return fail("LbfgsBaselineOptions.max_iterations = " + std::to_string(max_iterations) +
                " must be at least 1");
  if (!(initial_support >= 0) || !std::isfinite(initial_support))
    return fail("LbfgsBaselineOptions.initial_support = " + std::to_string(initial_support) +
                " must be finite and non-negative");
  if (num_threads < 1)
    return fail("LbfgsBaselineOptions.num_threads = " + std::to_string(num_threads) +
                " must be at least 1");
  return lbfgs.IsValid(why) && init.IsValid(why);
}

const char* ToString(LbfgsBaselineStatus status) {
  switch (status) {
    case LbfgsBaselineStatus::kConverged:
      return "converged";
    case LbfgsBaselineStatus::kMaxIterations:
      return "max_iterations";
    case LbfgsBaselineStatus::kLineSearchFailure:
      return "line_search_failure";
    case LbfgsBaselineStatus::kFailed:
      return "failed";
  }
  LOG(FATAL) << "unknown LbfgsBaselineStatus " << static_cast<int>(status);
  return "";
}

StatusOr<LbfgsBaselineResult> RunLbfgsBaseline(
    const PlanProblem& plan, const LbfgsBaselineOptions& options, const Trajectory& initial,
    const std::function<void(const OuterIterationLog&)>& progress) {
  if (Status inputs = CheckOptimizerInputs(plan, options, initial); !inputs.ok()) return inputs;
  if (Status finite = CheckStartIsFinite(plan, initial); !finite.ok()) return finite;
  const auto start = std::chrono::steady_clock::now();
  const bool has_contacts = plan.environment != nullptr && !plan.contact_candidates.empty();
  const int num_candidates = static_cast<int>(plan.contact_candidates.size());

  LbfgsBaselineResult result;
  result.frames = initial;
  result.frames.col(0) = plan.initial;
  const Dmp dmp(plan.dmp);
  Eigen::VectorXd w = dmp.InitialParameters(options.init);
  ContactSet contact_set(plan.num_frames, std::max(num_candidates, 1), plan.contact_set);
  ContactVariables variables =
      StartingContacts(plan, options, result.frames, has_contacts, &contact_set);

  int iterations = 0;
  ContactSetChange change;
  result.status = LbfgsBaselineStatus::kMaxIterations;
  while (iterations < options.max_iterations) {
    const JointPlanFunction function(plan, variables.contacts, options.num_threads);
    Eigen::VectorXd x = function.Pack(result.frames, variables.theta, w);
    LbfgsOptions run = options.lbfgs;
    run.max_iterations = std::min(run.max_iterations, options.max_iterations - iterations);
    const LbfgsObserver observer =
        RunObserver(function, dmp, variables.contacts, change, progress, &iterations, &result);
    StatusOr<MinimizerSummary> summary = MinimizeLbfgs(function, run, &x, observer);
    result.evaluations += function.num_evaluations();
    if (!summary.ok()) return summary.status();
    if (summary.value().status == MinimizerStatus::kFailure) {
      result.status = LbfgsBaselineStatus::kFailed;
      result.message = "L-BFGS: " + summary.value().message;
      break;
    }
    if (summary.value().iterations == 0) ++iterations;  // Every run uses up the budget.
    result.frames = function.Frames(x.data());
    result.state = function.State(x.data());
    variables.theta = function.Theta(x.data());
    w = function.DmpParameters(x.data());

    change = {};
    if (has_contacts)
      change = contact_set.Update(*plan.environment, CandidatePositions(plan, result.frames),
                                  result.state.forces);
    const bool changed = change.added + change.removed > 0;
    if (ShouldStop(summary.value().status, changed)) {
      result.status = summary.value().status == MinimizerStatus::kLineSearchFailure
                          ? LbfgsBaselineStatus::kLineSearchFailure
                          : LbfgsBaselineStatus::kConverged;
      break;
    }
    if (iterations >= options.max_iterations) break;
    if (changed)
      variables =
          FollowContactSet(plan, contact_set, result.frames, variables, options.initial_support);
    ++result.restarts;
  }
  // The state reported matches the final frames (the contact set of the last evaluation).
  result.dmp_parameters = w;
  result.tau = dmp.periodic() ? dmp.Tau(w) : 0.0;
  result.wall_seconds = SecondsSince(start);
  return result;
}

}  // namespace deformplan
