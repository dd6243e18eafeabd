// The one translation of scene keys into the solvers' option structs. The scene schema holds
// every key's default and range; the option structs hold no second default for a scene-level
// value, so what a scene file says (or its schema default) is what the solvers run with.
// Tool-level knobs that are not scene keys (e.g. deformplan_optimize's --patience) are set on
// the result by the tool.
#ifndef DEFORMPLAN_SOLVERS_SCENE_OPTIONS_H_
#define DEFORMPLAN_SOLVERS_SCENE_OPTIONS_H_

#include "core/body/precompute.h"
#include "core/base/status.h"
#include "core/scene/scene.h"
#include "solvers/hybrid_optimizer.h"
#include "solvers/lbfgs_baseline.h"
#include "solvers/seeded_multistart.h"

namespace deformplan {

// solver.threads: 0 means every core this process may use (at least 1).
int ResolveThreads(int threads);

// body.*: import scale, tetrahedralization, material, modes and modal derivatives.
PrecomputeOptions PrecomputeOptionsFromScene(const BodySettings& body);

// solver.* and controller.*: iterations, tolerances, threads and the period multi-start.
HybridOptions HybridOptionsFromScene(const Scene& scene);
// solver.starts and solver.start_iterations.
SeededMultiStartOptions SeededMultiStartOptionsFromScene(const Scene& scene);
// solver.*: the L-BFGS baseline's tolerances and threads (its iteration budget is not a key).
LbfgsBaselineOptions LbfgsOptionsFromScene(const Scene& scene);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_SCENE_OPTIONS_H_
