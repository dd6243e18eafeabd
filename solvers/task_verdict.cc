#include "solvers/task_verdict.h"

#include <glog/logging.h>

#include "solvers/initial_guess.h"

namespace deformplan {

namespace {

// The body's own scale of a term's unit (see TaskTermVerdict::reference).
double BodyScale(const PlanProblem& plan, const std::string& unit) {
  const double t_end = plan.num_frames * plan.time_step;
  if (unit == "m") return plan.body_size;
  if (unit == "m/s") return plan.body_size / t_end;
  if (unit == "rad/s") return 1.0 / t_end;
  CHECK_EQ(unit, "rad");
  return 1.0;
}

}  // namespace

std::map<std::string, TaskTermVerdict> JudgeTask(const PlanProblem& plan,
                                                 const Trajectory& frames, double tolerance) {
  const std::map<std::string, TaskError> asked = TaskErrors(plan, StaticGuess(plan));
  std::map<std::string, TaskTermVerdict> verdicts;
  for (const auto& [term, error] : TaskErrors(plan, frames)) {
    TaskTermVerdict& verdict = verdicts[term];
    verdict.error = error;
    verdict.asked = asked.at(term).value;
    const double scale = BodyScale(plan, error.unit);
    verdict.reference = verdict.asked >= 0.01 * scale ? verdict.asked : scale;
    verdict.relative = error.value / verdict.reference;
    verdict.met = error.value <= tolerance * verdict.reference;
  }
  return verdicts;
}

bool AllMet(const std::map<std::string, TaskTermVerdict>& verdicts) {
  for (const auto& [term, verdict] : verdicts)
    if (!verdict.met) return false;
  return true;
}

std::string JudgedStatus(const std::string& solver_status, bool task_met) {
  return solver_status == "converged" && !task_met ? "stalled" : solver_status;
}

}  // namespace deformplan
