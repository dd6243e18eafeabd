// deformplan_sweep: studies of many optimizer runs (core/study). `plan` expands a study file
// into a folder of resolved scenes; `run` does them here, N at a time; `submit` hands them to
// Slurm as a job array whose tasks call `run-task`; `status`, `retry` and `gather` read the
// records every run leaves. This file only turns the command line into the library's calls.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "core/base/atomic_file.h"
#include "core/study/duration.h"
#include "core/study/run_executor.h"
#include "core/study/slurm_batch.h"
#include "core/study/study_gather.h"
#include "core/study/study_manifest.h"
#include "core/study/study_status.h"
#include "tools/tool_flags.h"

DEFINE_string(out, "", "plan: the study folder to create; gather: the CSV file to write (the "
                       "SVG table goes next to it, .svg).");
DEFINE_int32(jobs, 1, "run, retry --engine=local: runs at a time, [1, 256].");
DEFINE_string(time_per_run, "1h",
              "Each run's own deadline (90, 90s, 20m, 1.5h); the run is killed with its "
              "process group and recorded as timeout when it passes.");
DEFINE_double(kill_grace, 5, "Seconds from SIGTERM at a run's deadline to SIGKILL, [0, 600].");
DEFINE_string(engine, "local", "submit, retry: local (run here) or slurm (a job array).");
DEFINE_int32(runs_per_task, 1, "slurm: runs one array task does one after another.");
DEFINE_int32(max_parallel, 0, "slurm: array tasks running at once (0 = no limit).");
DEFINE_string(sbatch_arg, "", "slurm: an extra sbatch option for the script, e.g. "
                              "--sbatch-arg=--partition=short; may be given several times.");
DEFINE_bool(dry_run, false, "slurm: write the sbatch script and print it, but do not submit.");
DEFINE_int32(batch, -1, "run-task: the batch (submission) number.");
DEFINE_int32(index, -1, "run-task: the array task index ($SLURM_ARRAY_TASK_ID).");
DEFINE_string(optimize, "", "The deformplan_optimize binary; default: the one next to this tool.");

namespace deformplan {
namespace {

constexpr char kUsage[] =
    "studies of many optimizer runs:\n"
    "  deformplan_sweep plan STUDY.json --out=DIR\n"
    "  deformplan_sweep run DIR [--jobs=N] [--time-per-run=1h]\n"
    "  deformplan_sweep submit DIR --engine=slurm --time-per-run=T [--runs-per-task=K]\n"
    "                   [--max-parallel=N] [--sbatch-arg=--opt=value ...] [--dry-run]\n"
    "  deformplan_sweep run-task DIR --batch=B --index=$SLURM_ARRAY_TASK_ID --time-per-run=T\n"
    "  deformplan_sweep status DIR\n"
    "  deformplan_sweep retry DIR [--engine=local|slurm] [the flags of run or submit]\n"
    "  deformplan_sweep gather DIR --out=summary.csv";

// Every --sbatch-arg / --sbatch_arg on the command line, "=value" or " value" (gflags keeps
// only the last).
std::vector<std::string> SbatchArgs(int argc, char** argv) {
  std::vector<std::string> args;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    for (const std::string name : {"--sbatch-arg", "--sbatch_arg", "-sbatch-arg", "-sbatch_arg"}) {
      if (a.rfind(name + "=", 0) == 0) args.push_back(a.substr(name.size() + 1));
      if (a == name && k + 1 < argc) args.push_back(argv[++k]);
    }
  }
  return args;
}

std::string AbsoluteFolder(const std::string& path) {
  std::string folder = std::filesystem::absolute(path).lexically_normal().string();
  while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
  return folder;
}

StatusOr<RunExecutorOptions> ExecutorOptions() {
  RunExecutorOptions o;
  o.optimize = FLAGS_optimize.empty() ? SiblingProgram("deformplan_optimize") : FLAGS_optimize;
  o.jobs = FLAGS_jobs;
  StatusOr<double> time = ParseDuration(FLAGS_time_per_run, "--time-per-run");
  if (!time.ok()) return time.status();
  o.time_per_run_s = time.value();
  o.kill_grace_s = FLAGS_kill_grace;
  const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  if (job != nullptr && task != nullptr) o.slurm_task = std::string(job) + "_" + task;
  std::string why;
  if (!o.IsValid(&why)) return Status::Error(why);
  return o;
}

StatusOr<SlurmSubmitOptions> SubmitOptions(const std::vector<std::string>& sbatch_args) {
  SlurmSubmitOptions o;
  StatusOr<double> time = ParseDuration(FLAGS_time_per_run, "--time-per-run");
  if (!time.ok()) return time.status();
  o.time_per_run_s = time.value();
  o.kill_grace_s = FLAGS_kill_grace;
  o.runs_per_task = FLAGS_runs_per_task;
  o.max_parallel = FLAGS_max_parallel;
  o.sbatch_args = sbatch_args;
  std::string why;
  if (!o.IsValid(&why)) return Status::Error(why);
  return o;
}

int PrintStatus(const StudyManifest& m) {
  StatusOr<std::vector<RunStatusRow>> rows = StudyStatus(m, LiveSlurmTasks());
  if (!rows.ok()) return Fail(rows.status().message());
  std::cout << StatusReport(m, rows.value());
  return 0;
}

// Runs `indices` here; exit 0 when all of them ended ok, 2 when some did not.
int RunHere(const StudyManifest& m, const std::vector<int>& indices) {
  StatusOr<RunExecutorOptions> options = ExecutorOptions();
  if (!options.ok()) return Fail(options.status().message());
  InstallStopSignalHandlers();
  StatusOr<ExecutionCounts> counts = ExecuteRuns(m, indices, options.value());
  if (!counts.ok()) return Fail(counts.status().message());
  const ExecutionCounts& c = counts.value();
  std::cout << m.dir << ": " << c.ok << " ok, " << c.failed << " failed, " << c.timeout
            << " timeout (" << c.skipped << " already ok)\n";
  return c.failed + c.timeout == 0 ? 0 : 2;
}

int Submit(const StudyManifest& m, const std::vector<int>& indices,
           const std::vector<std::string>& sbatch_args) {
  if (FLAGS_engine != "slurm")
    return Fail("--engine=" + FLAGS_engine + ": submitting needs --engine=slurm (retry also takes "
                "--engine=local)");
  if (indices.empty()) {
    std::cout << m.dir << ": nothing to submit\n";
    return 0;
  }
  StatusOr<SlurmSubmitOptions> options = SubmitOptions(sbatch_args);
  if (!options.ok()) return Fail(options.status().message());
  const SlurmBatch batch = GroupIntoTasks(NextBatchNumber(m.dir), indices, options.value());
  StatusOr<std::string> script =
      SbatchScript(m, batch, options.value(), SiblingProgram("deformplan_sweep"));
  if (!script.ok()) return Fail(script.status().message());
  if (Status s = WriteSlurmBatch(m.dir, batch, script.value()); !s.ok()) return Fail(s.message());
  if (FLAGS_dry_run) {
    std::cout << BatchScriptPath(m.dir, batch.number) << " (not submitted):\n" << script.value();
    return 0;
  }
  StatusOr<std::string> job = SubmitSlurmBatch(m.dir, batch.number);
  if (!job.ok()) return Fail(job.status().message());
  std::cout << "submitted batch " << batch.number << " (" << indices.size() << " runs in "
            << batch.tasks.size() << " array tasks) as job " << job.value() << "\n";
  return 0;
}

int Gather(const StudyManifest& m) {
  if (FLAGS_out.empty()) return Fail("gather needs --out=summary.csv");
  StatusOr<std::vector<RunStatusRow>> rows = StudyStatus(m, LiveSlurmTasks());
  if (!rows.ok()) return Fail(rows.status().message());
  StatusOr<StudyGather> gather = GatherStudy(m, rows.value());
  if (!gather.ok()) return Fail(gather.status().message());
  const std::string svg = std::filesystem::path(FLAGS_out).replace_extension(".svg").string();
  if (Status s = WriteFilesAtomically({{FLAGS_out, gather.value().csv}, {svg, gather.value().svg}});
      !s.ok())
    return Fail(s.message());
  std::cout << "wrote " << FLAGS_out << " and " << svg << "\n";
  if (!gather.value().best) {
    std::cout << "no ok run has the figure " << m.rank_by << "\n";
    return 0;
  }
  const StudyRun& best = m.runs[*gather.value().best];
  std::cout << "best run (" << ToString(m.rank_goal) << " " << m.rank_by << "): " << best.index
            << " " << best.id << " " << m.rank_by << " = " << gather.value().best_value;
  for (const auto& [key, value] : best.overrides) std::cout << "  " << key << "=" << value;
  std::cout << "\n  " << m.OutFolder(best) << "\n";
  return 0;
}

int Run(const std::string& verb, const std::string& path, const std::vector<std::string>& sbatch_args) {
  if (verb == "plan") {
    if (FLAGS_out.empty()) return Fail("plan needs --out=DIR");
    StatusOr<StudySpec> spec = LoadStudySpec(path);
    if (!spec.ok()) return Fail(spec.status().message());
    StatusOr<StudyManifest> m = PlanStudy(spec.value(), AbsoluteFolder(FLAGS_out));
    if (!m.ok()) return Fail(m.status().message());
    std::cout << "planned " << m.value().runs.size() << " runs in " << m.value().dir << "\n";
    return 0;
  }
  StatusOr<StudyManifest> loaded = LoadStudyManifest(AbsoluteFolder(path));
  if (!loaded.ok()) return Fail(loaded.status().message());
  const StudyManifest& m = loaded.value();
  if (verb == "status") return PrintStatus(m);
  if (verb == "gather") return Gather(m);
  if (verb == "run-task") {
    if (FLAGS_batch < 0 || FLAGS_index < 0) return Fail("run-task needs --batch and --index");
    StatusOr<std::vector<int>> indices = ReadBatchTask(m, FLAGS_batch, FLAGS_index);
    if (!indices.ok()) return Fail(indices.status().message());
    return RunHere(m, indices.value());
  }
  StatusOr<std::vector<RunStatusRow>> rows = StudyStatus(m, LiveSlurmTasks());
  if (!rows.ok()) return Fail(rows.status().message());
  const std::vector<int> pending = RunsIn(rows.value(), {RunState::kPending});
  if (verb == "run") return RunHere(m, pending);
  if (verb == "submit") return Submit(m, pending, sbatch_args);
  if (verb == "retry") {
    const std::vector<int> redo = RunsIn(
        rows.value(), {RunState::kPending, RunState::kFailed, RunState::kTimeout, RunState::kLost});
    if (FLAGS_engine == "local") return RunHere(m, redo);
    return Submit(m, redo, sbatch_args);
  }
  return Fail("unknown verb '" + verb + "' (see --help)");
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  const std::vector<std::string> sbatch_args = deformplan::SbatchArgs(argc, argv);
  deformplan::InitTool(deformplan::kUsage, __FILE__, &argc, &argv, /*max_positional=*/2);
  if (argc != 3) return deformplan::Fail("expected a verb and a path (see --help)");
  return deformplan::Run(argv[1], argv[2], sbatch_args);
}
