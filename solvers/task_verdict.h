// Whether a plan did what its task asked, for summaries: a run that stops at a stationary point
// far from its task must not read as a success (issue 11; README, "deformplan_optimize").
#ifndef DEFORMPLAN_SOLVERS_TASK_VERDICT_H_
#define DEFORMPLAN_SOLVERS_TASK_VERDICT_H_

#include <map>
#include <string>

#include "solvers/plan_metrics.h"

namespace deformplan {

struct TaskTermVerdict {
  TaskError error;  // The plan's.
  // The same term's error at the static start (p_0 held in every frame): the distance asked.
  double asked = 0;
  double relative = 0;  // error / asked (0 when both are 0, ∞ when only asked is).
  bool met = false;     // error ≤ tolerance · asked.
};

// One verdict per task term present (keys as TaskErrors). tolerance ∈ [0, 1]
// (task.tolerance).
std::map<std::string, TaskTermVerdict> JudgeTask(const PlanProblem& plan,
                                                 const Trajectory& frames, double tolerance);

bool AllMet(const std::map<std::string, TaskTermVerdict>& verdicts);

// The status a summary reports: "stalled" for a run that converged (its cost stopped falling)
// with a task term unmet, otherwise the solver's own status.
std::string JudgedStatus(const std::string& solver_status, bool task_met);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_TASK_VERDICT_H_
