// The optimizer: method, iteration counts, tolerances, continuation and multi-starts.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> SolverSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"solver", T::kObject, nullptr, Any(), nullptr, "", "The spacetime optimizer."},
    {"solver.method", T::kString, "\"hybrid\"", Any(), "hybrid|lbfgs", "",
     "hybrid: the alternating Q/W/f_E/P scheme; lbfgs: plain L-BFGS on C (baseline)."},
    {"solver.outer_iterations", T::kInteger, "100", Closed(1, 1000000), nullptr, "",
     "Outer iterations of the hybrid optimizer (iterations of L-BFGS)."},
    {"solver.lm_iterations", T::kInteger, "10", Closed(1, 10000), nullptr, "",
     "Levenberg-Marquardt iterations per P-step."},
    {"solver.function_tolerance", T::kNumber, "1e-8", Open(0, 1), nullptr, "",
     "Stop when the relative objective decrease falls below this."},
    {"solver.gradient_tolerance", T::kNumber, "1e-10", Open(0, 1), nullptr, "",
     "Stop when the gradient max-norm falls below this."},
    {"solver.threads", T::kInteger, "0", Closed(0, 1024), nullptr, "",
     "Worker threads; 0: all cores."},
    {"solver.continuation_factor", T::kNumber, "1", OpenClosed(0, 1), nullptr, "",
     "Hybrid: lambda_EOM of the first outer iteration, as a fraction of weights.eom; it "
     "rises geometrically to weights.eom over solver.continuation_iterations (1: off)."},
    {"solver.continuation_iterations", T::kInteger, "0", Closed(0, 1000000), nullptr, "",
     "Hybrid: length of the lambda_EOM ramp in outer iterations (0: off). A body at rest in "
     "a fluid has no drag gradient toward thrust; with the physics relaxed the task first "
     "pulls it along, and the returning lambda_EOM makes it swim instead."},
    {"solver.starts", T::kInteger, "1", Closed(1, 64), nullptr, "",
     "Hybrid: seeded multi-start. K runs with seeds initial.seed + k (the DMP's initial "
     "alpha, beta and the random start) each run solver.start_iterations outer iterations; "
     "the lowest total cost is continued for the rest (1: one run)."},
    {"solver.spread_periods", T::kBool, "false", Any(), nullptr, "",
     "Hybrid, periodic DMP, solver.starts > 1: start k of K also starts its controller at "
     "the period grid's position k / (K - 1) (controller.initial_period), so the starts "
     "differ in their first period as well as in their seed."},
    {"solver.start_iterations", T::kInteger, "5", Closed(1, 1000), nullptr, "",
     "Hybrid: outer iterations of each start of solver.starts before the best is kept."},
  };
}

}  // namespace deformplan
