// A study on a Slurm cluster: the runs to do are grouped into the tasks of one job array (a
// "batch"; retry submits a new one), written as <dir>/slurm/batch_<n>.tasks (one line of run
// indices per array task) and batch_<n>.sbatch, the script sbatch gets. Each array task runs
// `deformplan_sweep run-task <dir> --batch=<n> --index=$SLURM_ARRAY_TASK_ID`, which does its
// runs one after another, each with its own deadline (Slurm's --time, in whole minutes, is
// only the backstop). Scheduling is Slurm's; nothing here waits for or orders jobs.
#ifndef DEFORMPLAN_CORE_STUDY_SLURM_BATCH_H_
#define DEFORMPLAN_CORE_STUDY_SLURM_BATCH_H_

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/study/study_manifest.h"

namespace deformplan {

struct SlurmSubmitOptions {
  double time_per_run_s = 0;  // Each run's own deadline, s; > 0 (no default: runs differ).
  double kill_grace_s = 5;    // From SIGTERM at a run's deadline to SIGKILL, s; [0, 600].
  int runs_per_task = 1;      // Runs done one after another by one array task, [1, 10000].
  int max_parallel = 0;       // Array tasks running at once (sbatch --array=…%N); 0 = no limit.
  // Extra sbatch options, one "#SBATCH" line each ("--partition=short", "--mem=2G"); each
  // starts with "--" and has no line break. They come last, so they win over the defaults.
  std::vector<std::string> sbatch_args;

  bool IsValid(std::string* why) const;
};

struct SlurmBatch {
  int number = 0;                      // n of batch_<n>.*; 0, 1, … in submission order.
  std::vector<std::vector<int>> tasks;  // Run indices of each array task.
};

// `indices` in groups of options.runs_per_task, as batch `number`.
SlurmBatch GroupIntoTasks(int number, const std::vector<int>& indices,
                          const SlurmSubmitOptions& options);

// The number the next batch of `dir` gets: one more than the highest batch_<n>.tasks there.
int NextBatchNumber(const std::string& dir);

// The sbatch script of `batch`; `sweep` is the absolute path of deformplan_sweep. An error if
// the study folder's path cannot be written in #SBATCH lines (blanks or quotes in it).
// CHECKs that `options` is valid and the batch has tasks.
StatusOr<std::string> SbatchScript(const StudyManifest& manifest, const SlurmBatch& batch,
                                   const SlurmSubmitOptions& options, const std::string& sweep);

std::string BatchScriptPath(const std::string& dir, int number);

// Writes batch_<n>.tasks and batch_<n>.sbatch atomically (creating <dir>/slurm).
Status WriteSlurmBatch(const std::string& dir, const SlurmBatch& batch, const std::string& script);

// The run indices of array task `task` of batch `number`; errors name the file and the task.
StatusOr<std::vector<int>> ReadBatchTask(const StudyManifest& manifest, int number, int task);

// Submits the script with `sbatch --parsable` and records the job id in batch_<n>.job.
StatusOr<std::string> SubmitSlurmBatch(const std::string& dir, int number);

// For every run of a submitted batch (one with batch_<n>.job): the "<array job>_<task>" of the
// latest batch that holds it. Unreadable batch files are skipped: they only make status
// less precise.
std::map<int, std::string> SubmittedSlurmTasks(const StudyManifest& manifest);

// The ids "<array job>_<task>" of every array task squeue lists (pending or running), or
// nullopt when squeue is missing or fails.
std::optional<std::set<std::string>> LiveSlurmTasks();

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_SLURM_BATCH_H_
