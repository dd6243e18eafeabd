#include "solvers/hybrid_convergence.h"

#include <algorithm>

namespace deformplan {

bool HybridCostConverged(const std::vector<OuterIterationLog>& log, const HybridOptions& options,
                         bool narrows) {
  const int ramps = std::max(options.continuation_iterations,
                             narrows ? options.touch.iterations : 0);
  if (static_cast<int>(log.size()) <= options.patience + ramps) return false;
  const double before = log[log.size() - 1 - options.patience].total_cost;
  const double now = log.back().total_cost;
  const double decrease = before - now;
  return decrease >= 0 && decrease <= options.relative_tolerance * before;
}

}  // namespace deformplan
