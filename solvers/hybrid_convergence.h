// The hybrid optimizer's convergence test (HybridStatus::kConverged): when the outer loop may
// stop before HybridOptions::outer_iterations because the total cost has stopped falling.
#ifndef DEFORMPLAN_SOLVERS_HYBRID_CONVERGENCE_H_
#define DEFORMPLAN_SOLVERS_HYBRID_CONVERGENCE_H_

#include <vector>

#include "solvers/hybrid_optimizer.h"
#include "solvers/plan_result.h"

namespace deformplan {

// True when the total cost C fell, but by no more than options.relative_tolerance · C, over
// the last options.patience logged iterations, all of which ran with the full λ_EOM and (if
// `narrows`, the touch distance narrowing) the final touch distance. A cost that rose over the
// window is not convergence: the loop goes on (a rise is explained by an event such as a τ
// switch or a contact change, and may be undone), and ends with kMaxIterations if it never
// settles.
bool HybridCostConverged(const std::vector<OuterIterationLog>& log, const HybridOptions& options,
                         bool narrows);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_HYBRID_CONVERGENCE_H_
