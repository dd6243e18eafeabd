// deformplan_optimize --checkpoint_every and --resume, as a user (or a crash) would exercise
// them on the tiny letter T: killed with SIGKILL after a checkpoint, the resumed run ends with
// the files of the run that was never stopped (wall times aside); SIGINT and SIGTERM write a
// checkpoint and end "interrupted" with exit 3; a checkpoint of another scene or settings, or a
// damaged one, is refused naming the file and the problem.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/tiny_letter_t_scene.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing_util::ReadFile;
using testing_util::RunTool;
using testing_util::ToolRun;

const char kOptimize[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";
// Twenty iterations of 10–60 ms each; patience beyond them, so that every run does all twenty
// (and a kill after the first checkpoint lands well before the end).
const char kRun[] = "--outer_iterations=20 --patience=100";

// summary.json without the figures that measure time: the run's and the replay's
// wall_seconds, and the replay's cpu_seconds, frames_per_second and real_time_factor.
std::string Figures(const fs::path& summary) {
  std::istringstream in(ReadFile(summary));
  std::string kept, line;
  while (std::getline(in, line)) {
    bool timed = false;
    for (const char* key : {"\"wall_seconds\"", "\"cpu_seconds\"", "\"frames_per_second\"",
                            "\"real_time_factor\""})
      timed = timed || line.find(key) != std::string::npos;
    if (!timed) kept += line + "\n";
  }
  return kept;
}

// log.csv without its seconds_* columns.
std::string LogWithoutTimes(const fs::path& log) {
  std::istringstream in(ReadFile(log));
  std::string kept, line;
  std::vector<bool> timed;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (timed.empty())
      for (const std::string& name : cells) timed.push_back(name.rfind("seconds_", 0) == 0);
    for (size_t c = 0; c < cells.size(); ++c)
      if (c >= timed.size() || !timed[c]) kept += cells[c] + ",";
    kept += "\n";
  }
  return kept;
}

class OptimizeResume : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kOptimize)) << "build deformplan_optimize";
    WriteScene("scene.json", testing_util::TinyLetterTScene());
  }

  void WriteScene(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }

  std::string Arguments(const std::string& out, const std::string& flags,
                        const std::string& scene = "scene.json") const {
    return "--scene=" + (dir_ / scene).string() + " --out=" + (dir_ / out).string() + " " +
           kRun + " " + flags;
  }

  ToolRun Optimize(const std::string& out, const std::string& flags,
                   const std::string& scene = "scene.json") {
    return RunTool(kOptimize, Arguments(out, flags, scene), dir_);
  }

  // Starts the tool in the background, stdout into <out>.txt.
  pid_t Start(const std::string& out, const std::string& flags) {
    const std::string command =
        std::string("exec ") + kOptimize + " " + Arguments(out, flags) + " >" +
        (dir_ / (out + ".txt")).string() + " 2>&1";
    const pid_t pid = fork();
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  }

  // Waits (up to a minute) until `path` exists or the process `pid` has ended.
  static bool AwaitFile(const fs::path& path, pid_t pid) {
    for (int k = 0; k < 6000; ++k) {
      if (fs::exists(path)) return true;
      if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  // Runs with --checkpoint_every=0 and sends `signal` after the first outer iteration: the
  // checkpoint the stop writes, in <out>/checkpoint.bin.
  void Interrupt(const std::string& out, int signal, int* exit_code) {
    const pid_t pid = Start(out, "--checkpoint_every=0");
    ASSERT_GT(pid, 0);
    const fs::path progress = dir_ / (out + ".txt");
    for (int k = 0; k < 6000 && ReadFile(progress).find("[  1/20]") == std::string::npos; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(pid, signal);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    *exit_code = WEXITSTATUS(status);
  }

  void ExpectSameOutputs(const std::string& a, const std::string& b) {
    EXPECT_EQ(Figures(dir_ / a / "summary.json"), Figures(dir_ / b / "summary.json"));
    EXPECT_EQ(LogWithoutTimes(dir_ / a / "log.csv"), LogWithoutTimes(dir_ / b / "log.csv"));
    for (const char* file : {"trajectory.csv", "controller.json", "contact_forces.csv",
                             "replay.csv", "start.csv"})
      EXPECT_EQ(ReadFile(dir_ / a / file), ReadFile(dir_ / b / file)) << file;
  }

  const testing_util::ScratchDir scratch_{"optimize_resume"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(OptimizeResume, KilledAfterACheckpointAndResumedItEndsAsTheUninterruptedRun) {
  const ToolRun whole = Optimize("whole", "");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_FALSE(fs::exists(dir_ / "whole" / "checkpoint.bin")) << "a finished run keeps none";

  const pid_t pid = Start("killed", "--checkpoint_every=1");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(AwaitFile(dir_ / "killed" / "checkpoint.bin", pid))
      << ReadFile(dir_ / "killed.txt");
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill";
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "summary.json"));

  const ToolRun resumed = Optimize("killed", "--checkpoint_every=1 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("resuming " + (dir_ / "killed" / "checkpoint.bin").string() +
                                     " after outer iteration"));
  ExpectSameOutputs("whole", "killed");
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "checkpoint.bin"));
}

TEST_F(OptimizeResume, SigintAndSigtermWriteACheckpointAndEndInterrupted) {
  for (int signal : {SIGINT, SIGTERM}) {
    const std::string out = signal == SIGINT ? "int" : "term";
    int exit_code = -1;
    ASSERT_NO_FATAL_FAILURE(Interrupt(out, signal, &exit_code));
    EXPECT_EQ(exit_code, 3) << ReadFile(dir_ / (out + ".txt"));
    EXPECT_TRUE(fs::exists(dir_ / out / "checkpoint.bin")) << out;
    EXPECT_THAT(ReadFile(dir_ / out / "summary.json"), HasSubstr("\"status\": \"interrupted\""));
    EXPECT_THAT(ReadFile(dir_ / (out + ".txt")), HasSubstr("interrupted: the state is in "));
  }
  // The interrupted run continues to the uninterrupted one's end.
  const ToolRun resumed = Optimize("term", "--resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const ToolRun whole = Optimize("whole", "");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  ExpectSameOutputs("whole", "term");
}

TEST_F(OptimizeResume, AnotherScenesOrSettingsCheckpointOrADamagedOneIsRefused) {
  int exit_code = -1;
  ASSERT_NO_FATAL_FAILURE(Interrupt("out", SIGTERM, &exit_code));
  const fs::path checkpoint = dir_ / "out" / "checkpoint.bin";
  ASSERT_TRUE(fs::exists(checkpoint));
  const std::string bytes = ReadFile(checkpoint);

  std::string other = testing_util::TinyLetterTScene();
  other.replace(other.find("\"weight\": 1}"), 12, "\"weight\": 2}");
  WriteScene("other.json", other);
  ToolRun run = Optimize("out", "--resume", "other.json");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("--resume: " + checkpoint.string() +
                                 ": made from another scene (after flag overrides): "
                                 "task.height.weight is 2.0 here, 1.0 in the checkpoint"));
  run = Optimize("out", "--resume --seed=5");
  EXPECT_THAT(run.err, HasSubstr(checkpoint.string() + ": made from another scene (after flag "
                                 "overrides): initial.seed is 5 here, 0 in the checkpoint"));
  run = Optimize("out", "--resume --patience=7");
  EXPECT_THAT(run.err, HasSubstr(checkpoint.string() + ": made with other settings"));
  EXPECT_THAT(run.err, HasSubstr("patience=100"));

  std::ofstream(checkpoint, std::ios::binary) << bytes.substr(0, bytes.size() - 5);
  run = Optimize("out", "--resume");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("--resume: " + checkpoint.string() + ": truncated checkpoint"));
  std::string flipped = bytes;
  flipped[bytes.size() - 9] ^= 1;
  std::ofstream(checkpoint, std::ios::binary) << flipped;
  run = Optimize("out", "--resume");
  EXPECT_THAT(run.err, HasSubstr(checkpoint.string() + ": checksum mismatch"));
  fs::remove(checkpoint);
  run = Optimize("out", "--resume");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("--resume: " + checkpoint.string()));
}

TEST_F(OptimizeResume, RunsThatAreNotCheckpointedRefuseToResumeAndBadFlagsAreNamed) {
  ToolRun run = Optimize("out", "--resume --starts=2");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("--resume: solver.starts > 1 runs are not checkpointed"));
  run = Optimize("out", "--resume --solver=lbfgs");
  EXPECT_THAT(run.err, HasSubstr("--resume: --solver=lbfgs runs are not checkpointed"));
  run = Optimize("out", "--checkpoint_every=-1");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("--checkpoint_every=-1 must be non-negative"));
}

}  // namespace
}  // namespace deformplan
