// The records a study keeps per run, in its run folder: started.json when a run is launched
// (who runs it: host and pid, or the Slurm array task) and result.json when it has ended (how).
// Both are written atomically, so a record is either whole or absent; a run with a start
// record, no result and no live process is "lost" (its runner was killed without warning).
#ifndef DEFORMPLAN_CORE_STUDY_RUN_RECORD_H_
#define DEFORMPLAN_CORE_STUDY_RUN_RECORD_H_

#include <optional>
#include <set>
#include <string>

#include "core/base/status.h"

namespace deformplan {

enum class RunState {
  kPending,  // Never started (or its records were cleared for a retry).
  kQueued,   // Submitted to Slurm; its array task has not started it yet.
  kRunning,  // Started; its process (or Slurm task) is still alive.
  kOk,       // The optimizer exited 0 and wrote summary.json.
  kFailed,   // Exited non-zero, was killed by a signal, or could not start.
  kTimeout,  // Killed at its deadline, or stopped by SIGTERM to its runner.
  kLost,     // Started, no result, and nothing alive runs it.
};
const char* ToString(RunState state);

struct RunResult {
  RunState state = RunState::kFailed;  // kOk, kFailed or kTimeout.
  int exit_code = -1;                  // The optimizer's exit code; -1 if it did not exit.
  int signal = 0;                      // The signal that ended it; 0 if none.
  double wall_seconds = 0;
  std::string message;                 // Why, for people: "deadline of 30 s", "SIGABRT", …
};

struct RunStart {
  std::string host;
  int pid = 0;            // The runner's process (the sweep, or its run-task).
  std::string slurm_task; // "<array job id>_<task id>" under Slurm, else empty.
};

Status WriteRunResult(const std::string& run_folder, const RunResult& result);
// Absent (nullopt) when the run has no result file; an error if it is unreadable.
StatusOr<std::optional<RunResult>> ReadRunResult(const std::string& run_folder);
Status WriteRunStart(const std::string& run_folder, const RunStart& start);
StatusOr<std::optional<RunStart>> ReadRunStart(const std::string& run_folder);

// The run's state from its records. `live_slurm_tasks`: the "<job>_<task>" ids squeue lists,
// or nullopt where squeue is not available (a Slurm-started run then counts as running, since
// nothing says it died). A local run is alive when its runner's pid exists on this host.
StatusOr<RunState> RunStateOf(const std::string& run_folder,
                              const std::optional<std::set<std::string>>& live_slurm_tasks);

// This machine's host name.
std::string HostName();

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_RUN_RECORD_H_
