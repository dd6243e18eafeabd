#include "solvers/task_verdict.h"

#include <limits>

#include "solvers/initial_guess.h"

namespace deformplan {

std::map<std::string, TaskTermVerdict> JudgeTask(const PlanProblem& plan,
                                                 const Trajectory& frames, double tolerance) {
  const std::map<std::string, TaskError> asked = TaskErrors(plan, StaticGuess(plan));
  std::map<std::string, TaskTermVerdict> verdicts;
  for (const auto& [term, error] : TaskErrors(plan, frames)) {
    TaskTermVerdict& verdict = verdicts[term];
    verdict.error = error;
    verdict.asked = asked.at(term).value;
    if (verdict.asked > 0)
      verdict.relative = error.value / verdict.asked;
    else if (error.value > 0)
      verdict.relative = std::numeric_limits<double>::infinity();
    verdict.met = error.value <= tolerance * verdict.asked;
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
