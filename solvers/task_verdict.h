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
  // What the error is measured against: `asked`, or, for a term that asks (almost) nothing,
  // such as a target at the start, the body's own scale in the term's unit (body size L in m,
  // L / t_end in m/s, 1 rad, 1 / t_end in rad/s), so that "stay here" is judged, and finitely.
  double reference = 0;
  double relative = 0;  // error / reference.
  bool met = false;     // error ≤ tolerance · reference.
};

// One verdict per task term present (keys as TaskErrors). tolerance ∈ [0, 1]
// (task.tolerance). A term asks "almost nothing" when asked is below 1% of the body's scale.
std::map<std::string, TaskTermVerdict> JudgeTask(const PlanProblem& plan,
                                                 const Trajectory& frames, double tolerance);

bool AllMet(const std::map<std::string, TaskTermVerdict>& verdicts);

// The status a summary reports: "stalled" for a run that converged (its cost stopped falling)
// with a task term unmet, otherwise the solver's own status.
std::string JudgedStatus(const std::string& solver_status, bool task_met);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_TASK_VERDICT_H_
