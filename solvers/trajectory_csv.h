// The trajectory as CSV, the format deformplan_optimize writes (trajectory.csv) and reads back
// as a starting trajectory (--initial_trajectory): a warm restart from an earlier run, or a
// hand-made guess such as a ballistic arc.
#ifndef DEFORMPLAN_SOLVERS_TRAJECTORY_CSV_H_
#define DEFORMPLAN_SOLVERS_TRAJECTORY_CSV_H_

#include <string>
#include <vector>

#include "core/base/status.h"
#include "solvers/plan_problem.h"

namespace deformplan {

// Header `frame,t,u0..u{r-1},c_x,c_y,c_z,w_x,w_y,w_z[,clearance]`, then one row per frame
// i = 0..T: i, i h, p_i and, when `clearance` is not empty (T + 1 entries), its clearance.
std::string TrajectoryToCsv(const PlanProblem& plan, const Trajectory& frames,
                            const std::vector<double>& clearance);

// Reads a trajectory (n × (T + 1)) for `plan` from CSV text as written above; `source` names
// the file in messages. The header must match the plan's layout (a trailing `clearance`
// column is ignored), there must be exactly T + 1 rows numbered 0..T, and column 0 must equal
// plan.initial (the start is given, not optimized).
StatusOr<Trajectory> TrajectoryFromCsv(const PlanProblem& plan, const std::string& text,
                                       const std::string& source);

// The same format with any number (≥ 1) of rows numbered 0, 1, ... and any first frame: what
// only looks at a motion reads (deformplan_render), e.g. a deformplan_simulate --duration
// replay longer than the horizon.
StatusOr<Trajectory> TrajectoryOfAnyLengthFromCsv(const PlanProblem& plan,
                                                  const std::string& text,
                                                  const std::string& source);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_TRAJECTORY_CSV_H_
