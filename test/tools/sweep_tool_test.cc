// deformplan_sweep with the local engine, as a user runs it: a six-run study of tiny scenes in
// which one run aborts and one hangs, then retry; the sweep stopped by SIGTERM and killed by
// SIGKILL; bad study files; the sbatch script of a dry run.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/tiny_study.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing_util::kSweepTool;
using testing_util::ReadFile;
using testing_util::RunTool;
using testing_util::ToolRun;

class SweepTool : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kSweepTool)) << "build deformplan_sweep and deformplan_optimize";
    study_file_ = testing_util::WriteTinyStudy(dir_);
    study_ = dir_ / "study";
  }

  ToolRun Sweep(const std::string& arguments, const std::string& env = "") {
    return RunTool(env + " " + kSweepTool, arguments, dir_);
  }
  void Plan() {
    const ToolRun plan = Sweep("plan " + study_file_.string() + " --out=" + study_.string());
    ASSERT_EQ(plan.exit_code, 0) << plan.err;
    ASSERT_THAT(plan.out, HasSubstr("planned 6 runs"));
  }
  // Starts `sweep run` in the background (hanging run 0, one job, `deadline`) and waits until
  // run 0 has started; returns the sweep's pid.
  int StartHangingSweep(const std::string& deadline = "60s") {
    const std::string command = "DEFORMPLAN_TEST_FAULTS=0=hang " + std::string(kSweepTool) +
                                " run " + study_.string() + " --jobs=1 --kill_grace=1 --time-per-run=" +
                                deadline + " >" +
                                (dir_ / "bg.log").string() + " 2>&1 & echo $! >" +
                                (dir_ / "bg.pid").string();
    EXPECT_EQ(std::system(command.c_str()), 0);
    int pid = 0;
    std::ifstream(dir_ / "bg.pid") >> pid;
    for (int k = 0; k < 200 && !AnyStarted(); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // The optimizer is running.
    return pid;
  }
  bool AnyStarted() const {
    for (const auto& run : fs::directory_iterator(study_ / "runs"))
      if (fs::exists(run.path() / "started.json")) return true;
    return false;
  }
  static void WaitForExit(int pid) {
    for (int k = 0; k < 600 && ::kill(pid, 0) == 0; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }

  const testing_util::ScratchDir scratch_{"sweep"};
  const fs::path dir_ = scratch_.path();
  fs::path study_file_, study_;
};

// The status line of run `index`.
std::string StatusLine(const std::string& status, int index) {
  std::istringstream lines(status);
  char prefix[8];
  std::snprintf(prefix, sizeof prefix, "%4d  ", index);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

TEST_F(SweepTool, LocalEngineRecordsAbortAndHangAndRetryRunsOnlyThose) {
  Plan();
  const ToolRun run = Sweep("run " + study_.string() + " --jobs=2 " + testing_util::kSweepDeadline,
                            testing_util::kSweepFaults);
  EXPECT_EQ(run.exit_code, 2) << run.err;  // Not every run ended ok.
  const ToolRun status = Sweep("status " + study_.string());
  ASSERT_EQ(status.exit_code, 0) << status.err;
  EXPECT_THAT(status.out, HasSubstr("\n4 ok, 1 failed, 1 timeout\n")) << status.out;
  EXPECT_THAT(StatusLine(status.out, 1), HasSubstr("failed   signal 6")) << status.out;
  EXPECT_THAT(StatusLine(status.out, 4), HasSubstr("timeout")) << status.out;
  EXPECT_THAT(StatusLine(status.out, 4), HasSubstr("deadline of 10 s")) << status.out;
  const std::map<std::string, std::string> finished = testing_util::OkRunFiles(study_);
  EXPECT_EQ(testing_util::OkRunCount(finished), 4);

  // `run` starts pending runs only: there are none.
  const ToolRun again = Sweep("run " + study_.string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("0 ok, 0 failed, 0 timeout"));

  const ToolRun retry = Sweep("retry " + study_.string() + " --jobs=2 " + testing_util::kSweepDeadline);
  EXPECT_EQ(retry.exit_code, 0) << retry.err;
  EXPECT_THAT(retry.out, HasSubstr(": 2 ok, 0 failed, 0 timeout"));
  EXPECT_THAT(Sweep("status " + study_.string()).out, HasSubstr("\n6 ok\n"));
  const std::map<std::string, std::string> after = testing_util::OkRunFiles(study_);
  for (const auto& [path, bytes] : finished) {
    ASSERT_TRUE(after.count(path)) << path;
    EXPECT_EQ(after.at(path), bytes) << path << " changed";
  }

  const ToolRun gather = Sweep("gather " + study_.string() + " --out=" + (dir_ / "s.csv").string());
  ASSERT_EQ(gather.exit_code, 0) << gather.err;
  EXPECT_THAT(gather.out, HasSubstr("best run (minimize cost.total): "));
  const std::string csv = ReadFile(dir_ / "s.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7) << csv;
  EXPECT_THAT(csv, HasSubstr("index,id,state,weights.eom,solver.lm_iterations,run_wall_seconds,"));
  EXPECT_THAT(csv, HasSubstr(",cost.total,"));
  EXPECT_THAT(ReadFile(dir_ / "s.svg"), HasSubstr("<svg"));
}

TEST_F(SweepTool, SigtermToTheSweepRecordsTimeoutAndLeavesTheRestPending) {
  Plan();
  const int pid = StartHangingSweep();
  ASSERT_GT(pid, 0);
  ::kill(pid, SIGTERM);
  WaitForExit(pid);
  const std::string status = Sweep("status " + study_.string()).out;
  EXPECT_THAT(StatusLine(status, 0), HasSubstr("timeout")) << status;
  EXPECT_THAT(StatusLine(status, 0), HasSubstr("runner stopped by Terminated")) << status;
  EXPECT_THAT(status, HasSubstr("\n1 timeout, 5 pending\n")) << status;
}

TEST_F(SweepTool, SigkillToTheSweepLeavesALostRunAndNoOrphan) {
  Plan();
  const int pid = StartHangingSweep();
  ASSERT_GT(pid, 0);
  ::kill(pid, SIGKILL);
  WaitForExit(pid);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string status = Sweep("status " + study_.string()).out;
  EXPECT_THAT(StatusLine(status, 0), HasSubstr("lost")) << status;
  // The hanging optimizer died with its parent (PR_SET_PDEATHSIG). "[d]" keeps the pattern
  // from matching the shell that runs pgrep.
  const ToolRun orphans = RunTool("pgrep", "-f '[d]eformplan_optimize --scene=" + study_.string() + "'", dir_);
  EXPECT_EQ(orphans.exit_code, 1) << "still running: " << orphans.out;
}

// The number before " ok," in a sweep's last line, e.g. "/study: 3 ok, 0 failed, …".
int OkCount(const std::string& output) {
  std::smatch match;
  return std::regex_search(output, match, std::regex(R"(: (\d+) ok, )")) ? std::stoi(match[1]) : -1;
}

TEST_F(SweepTool, TwoSweepsOnOneStudyDoEachRunOnce) {
  Plan();
  // The first sweep hangs on run 0 for 3 s, then goes on with 1–5, which the second is doing.
  const int first = StartHangingSweep("3s");
  ASSERT_GT(first, 0);
  const ToolRun second = Sweep("run " + study_.string() + " --jobs=2");
  EXPECT_EQ(second.exit_code, 0) << second.err;
  WaitForExit(first);
  const std::string first_output = ReadFile(dir_ / "bg.log");
  EXPECT_EQ(OkCount(first_output) + OkCount(second.out), 5) << first_output << second.out;
  const std::string status = Sweep("status " + study_.string()).out;
  EXPECT_THAT(status, HasSubstr("\n5 ok, 1 timeout\n")) << status;
}

TEST_F(SweepTool, PlanNamesTheStudyFileAndKeyOfABadOverride) {
  std::ofstream(dir_ / "bad.json") << R"({"base_scene": "tiny.json",
    "overrides": {"weights.eom": [1, -2]}, "rank_by": "cost.total"})";
  ToolRun plan = Sweep("plan " + (dir_ / "bad.json").string() + " --out=" + study_.string());
  EXPECT_EQ(plan.exit_code, 1);
  EXPECT_THAT(plan.err, HasSubstr("bad.json: overrides.weights.eom[1]")) << plan.err;
  EXPECT_FALSE(fs::exists(study_ / "manifest.json"));

  std::ofstream(dir_ / "bad.json") << R"({"base_scene": "tiny.json",
    "overrides": {"weights.eomm": [1]}, "rank_by": "cost.total"})";
  plan = Sweep("plan " + (dir_ / "bad.json").string() + " --out=" + study_.string());
  EXPECT_THAT(plan.err, HasSubstr("weights.eomm is not a scene value key")) << plan.err;

  std::ofstream(dir_ / "bad.json") << R"({"base_scene": "tiny.json",
    "overrides": {"solver.lm_iterations": "5..2"}, "rank_by": "cost.total"})";
  plan = Sweep("plan " + (dir_ / "bad.json").string() + " --out=" + study_.string());
  EXPECT_THAT(plan.err, HasSubstr("overrides.solver.lm_iterations: range '5..2' is empty")) << plan.err;

  const ToolRun extra = Sweep("status a b");
  EXPECT_EQ(extra.exit_code, 1);
  EXPECT_THAT(extra.err, HasSubstr("unexpected argument 'b'"));
}

TEST_F(SweepTool, PlanningTwiceKeepsTheIdsAndAnotherStudyIsRefused) {
  Plan();
  const std::string manifest = ReadFile(study_ / "manifest.json");
  Plan();
  EXPECT_EQ(ReadFile(study_ / "manifest.json"), manifest);
  std::ofstream(dir_ / "other.json") << R"({"base_scene": "tiny.json",
    "overrides": {"weights.eom": [2]}, "rank_by": "cost.total"})";
  const ToolRun other = Sweep("plan " + (dir_ / "other.json").string() + " --out=" + study_.string());
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_THAT(other.err, HasSubstr("holds another study"));
}

TEST_F(SweepTool, DryRunWritesTheArrayScriptWithoutSubmitting) {
  Plan();
  const ToolRun dry = Sweep("submit " + study_.string() +
                            " --engine=slurm --time-per-run=20m --runs-per-task=2 --max-parallel=2"
                            " --sbatch-arg=--partition=short --sbatch-arg=--mem=1G --dry-run");
  ASSERT_EQ(dry.exit_code, 0) << dry.err;
  const std::string script = ReadFile(study_ / "slurm/batch_0.sbatch");
  EXPECT_THAT(dry.out, HasSubstr(script));
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-2%2\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --time=42\n"));  // 2 × (1200 + 5) s + 60 s, in minutes.
  EXPECT_THAT(script, HasSubstr("#SBATCH --partition=short\n#SBATCH --mem=1G\n"));
  EXPECT_THAT(script, HasSubstr(" run-task '" + study_.string() +
                                "' --batch=0 --index=\"$SLURM_ARRAY_TASK_ID\" --time_per_run=1200"));
  EXPECT_EQ(ReadFile(study_ / "slurm/batch_0.tasks"), "0 1\n2 3\n4 5\n");
  EXPECT_FALSE(fs::exists(study_ / "slurm/batch_0.job"));
  const ToolRun bad = Sweep("submit " + study_.string() + " --engine=slurm --time-per-run=0");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.err, HasSubstr("--time-per-run: '0' is not a duration > 0"));
}

}  // namespace
}  // namespace deformplan
