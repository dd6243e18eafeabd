#include "solvers/plan_memory.h"

#include <string>

#include "core/base/memory_limit.h"

namespace deformplan {

double EstimatePlanBytes(const PlanProblem& plan) {
  const double n = plan.dof();
  const double candidates = static_cast<double>(plan.contact_candidates.size());
  const double kinetic = static_cast<double>(plan.eom.kinetic_vertices.size());
  const double per_frame = 8.0 * 3.0 * n * (3.0 * candidates + kinetic) + 8.0 * 3.0 * n * n;
  return per_frame * plan.num_frames;
}

Status CheckPlanFitsMemory(const PlanProblem& plan, double limit_bytes) {
  return CheckMemoryEstimate("horizon.frames = " + std::to_string(plan.num_frames) +
                                 ": the plan's objective",
                             EstimatePlanBytes(plan), limit_bytes);
}

}  // namespace deformplan
