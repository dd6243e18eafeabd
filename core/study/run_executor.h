// Running a study's runs on this machine: each run is deformplan_optimize on its resolved
// scene, a child process in its own group with its own deadline, N at a time. Used by the
// local engine (`deformplan_sweep run`) and inside each Slurm array task (`run-task`, N = 1).
#ifndef DEFORMPLAN_CORE_STUDY_RUN_EXECUTOR_H_
#define DEFORMPLAN_CORE_STUDY_RUN_EXECUTOR_H_

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/study/study_manifest.h"

namespace deformplan {

struct RunExecutorOptions {
  std::string optimize;          // Path of the deformplan_optimize binary; executable.
  int jobs = 1;                  // Runs at a time, [1, 256].
  double time_per_run_s = 3600;  // Each run's own deadline, s; > 0.
  double kill_grace_s = 5;       // From SIGTERM at the deadline to SIGKILL, s; [0, 600].
  std::string slurm_task;        // "<array job>_<task>" when run inside Slurm, for started.json.

  bool IsValid(std::string* why) const;
};

struct ExecutionCounts {
  int ok = 0;
  int failed = 0;
  int timeout = 0;
  int skipped = 0;  // Already ok, or started by another live runner: never touched.
};

// Runs the manifest's runs `indices` in that order, `jobs` at a time. A run that has an ok
// result, or that another live runner has started, is skipped; any other run starts afresh (its old out/ and records are removed),
// gets started.json, and ends with result.json: ok, failed (exit code or signal) or timeout
// (killed with its group at its deadline). When a stop signal arrives (see
// InstallStopSignalHandlers) the running runs are killed with their groups and recorded as
// timeout, and the ones not yet started stay pending. Errors are for records that cannot be
// written. CHECKs that `options` is valid.
//
// Test hook: the environment variable DEFORMPLAN_TEST_FAULTS="<index>=<fault>,…" passes
// DEFORMPLAN_TEST_FAULT=<fault> to run <index>'s optimizer (see deformplan_optimize).
StatusOr<ExecutionCounts> ExecuteRuns(const StudyManifest& manifest, const std::vector<int>& indices,
                                      const RunExecutorOptions& options);

// SIGTERM, SIGINT and SIGHUP then request a stop instead of killing the process, so that the
// runs in flight are ended and recorded. Slurm sends SIGTERM at a task's time limit.
void InstallStopSignalHandlers();

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_RUN_EXECUTOR_H_
