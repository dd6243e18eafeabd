// deformplan_bench's suites that time whole optimizer runs: `deformplan_optimize` on shipped
// scenes, run as a user would (child processes, through the study machinery of core/study), and
// read back from each run's log.csv (seconds per outer iteration) and summary.json.
//   scaling: time per outer iteration at 50, 100, 200, 400 frames and at about 1k, 10k and 50k
//            vertices with the same r (the letter T; goals 400/200 ≤ 2.2 and 50k/1k ≤ 1.5);
//   threads: one against two threads on the same run (goal ≥ 1.7×);
//   table41: the seed's Table 4.1, the hybrid against the L-BFGS baseline on two planar
//            problems: outer iterations and wall time each needs to reach a common target, the
//            higher of their best costs (goals ≥ 20× fewer iterations, ≥ 10× less time).
#ifndef DEFORMPLAN_TOOLS_BENCH_OPTIMIZER_SUITES_H_
#define DEFORMPLAN_TOOLS_BENCH_OPTIMIZER_SUITES_H_

#include <string>
#include <vector>

#include "core/base/status.h"
#include "tools/bench/bench_report.h"

namespace deformplan {

struct OptimizerBenchOptions {
  std::string optimize;    // deformplan_optimize binary.
  std::string scenes_dir;  // The repository's scenes/ folder.
  std::string work_dir;    // Where the runs' folders go (one study per case).
  bool quick = false;      // Minimal sizes and iterations (the ctest smoke run).
};

StatusOr<std::vector<BenchCase>> RunScalingSuite(const OptimizerBenchOptions& options);
StatusOr<std::vector<BenchCase>> RunThreadsSuite(const OptimizerBenchOptions& options);
StatusOr<std::vector<BenchCase>> RunTable41Suite(const OptimizerBenchOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_BENCH_OPTIMIZER_SUITES_H_
