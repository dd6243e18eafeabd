// deformplan_optimize on SIGTERM (a study's deadline, Slurm's time limit): it stops after the
// outer iteration in flight, writes its checkpoint and its outputs with the state so far
// (status "interrupted"), then exits 3.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/tiny_study.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

TEST(OptimizeStop, SigtermWritesTheStateSoFarAndExits3) {
  const testing_util::ScratchDir scratch("optimize_stop");
  const fs::path& dir = scratch.path();
  testing_util::WriteTinyStudy(dir);
  const std::string tool = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";
  const std::string scene = "--scene=" + (dir / "tiny.json").string();
  const std::string out = "--out=" + (dir / "out").string();
  const std::string log = (dir / "stdout.txt").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    execl(tool.c_str(), tool.c_str(), scene.c_str(), out.c_str(), "--outer_iterations=2000",
          "--patience=5000", static_cast<char*>(nullptr));
    _exit(127);
  }
  // SIGTERM once the first outer iteration is done: the optimizer has a state to keep.
  for (int k = 0; k < 600 && testing_util::ReadFile(log).find("[  1/2000]") == std::string::npos; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 3) << testing_util::ReadFile(log);
  const std::string summary = testing_util::ReadFile(dir / "out" / "summary.json");
  EXPECT_THAT(summary, testing::HasSubstr("\"status\": \"interrupted\""));
  EXPECT_TRUE(fs::exists(dir / "out" / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "checkpoint.bin"));
}

}  // namespace
}  // namespace deformplan
