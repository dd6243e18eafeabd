// deformplan_bench --suite=replay: steps per second of the open-loop replay
// (solvers/controller_replay.h, the code of deformplan_simulate) on the shipped scenes, with
// issue 13's goals on the real-time factor (≥ 100× on the swimmer, ≥ 20× on the letter T).
#ifndef DEFORMPLAN_TOOLS_BENCH_REPLAY_SUITE_H_
#define DEFORMPLAN_TOOLS_BENCH_REPLAY_SUITE_H_

#include <string>
#include <vector>

#include "core/base/status.h"
#include "tools/bench/bench_report.h"

namespace deformplan {

struct ReplayBenchOptions {
  std::string scenes_dir;  // The repository's scenes/ folder.
  // DIR/<scene stem>/controller.json are the controllers to replay (deformplan_optimize
  // output folders, one per scene); every shipped scene with one is timed. Empty: the two
  // gallery scenes with goals (swimmer_wave, letter_t_jump) replay the passive controller
  // W = 0, named so in the case's setup: a smoke figure, not the gait's.
  std::string controllers_dir;
  bool quick = false;  // 4 steps, one repetition (the ctest smoke run).
};

// One case per scene: the replay's wall time (median of 3 repetitions), with its CPU time,
// steps, converged steps, Newton iterations and contact solves per step as figures, and the
// real-time factor as the ratio. Fails when --controllers names a folder with no controller of
// a shipped scene, or a controller does not fit its scene.
StatusOr<std::vector<BenchCase>> RunReplaySuite(const ReplayBenchOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_BENCH_REPLAY_SUITE_H_
