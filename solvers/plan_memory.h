// The size of a plan before optimizing it: a horizon of 100000 frames is in range, but its
// objective would not fit in memory.
#ifndef DEFORMPLAN_SOLVERS_PLAN_MEMORY_H_
#define DEFORMPLAN_SOLVERS_PLAN_MEMORY_H_

#include "core/base/status.h"
#include "solvers/plan_problem.h"

namespace deformplan {

// Estimated peak memory of an optimizer's objective, bytes: per frame, the frame cache's
// vertex Jacobians (3 × n doubles per contact candidate and kinetic vertex), the Jacobians of
// C_ENV and C_SHUFFLE (two 3 × n blocks per candidate) and C_EOM's n × 3n block. Measured on
// the 114-vertex letter T (n = 10, 100 candidates, 30 kinetic vertices): 74 kB per frame
// between 500 and 2,000 frames, against 82 kB by this formula.
double EstimatePlanBytes(const PlanProblem& plan);

// CheckMemoryEstimate of EstimatePlanBytes, naming horizon.frames.
Status CheckPlanFitsMemory(const PlanProblem& plan, double limit_bytes);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PLAN_MEMORY_H_
