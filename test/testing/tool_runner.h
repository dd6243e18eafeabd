// Running a built tool binary as a user would, for the tests of test/tools/.
#ifndef DEFORMPLAN_TEST_TESTING_TOOL_RUNNER_H_
#define DEFORMPLAN_TEST_TESTING_TOOL_RUNNER_H_

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace deformplan {
namespace testing_util {

struct ToolRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

// A fresh, empty folder for a test's files, removed with everything in it when it goes out of
// scope (a fixture member: one per test; a static one: one per suite). Its name is `label`, the
// process id and a per-process count, under `root` (the test temp dir unless given), so
// parallel ctest processes and repeated tests never share one. No test name in it: paths stay
// short enough for the Unix socket paths (108 bytes) that the private Slurm's daemons put there.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& label,
                      const std::filesystem::path& root = ::testing::TempDir()) {
    static std::atomic<int> count{0};
    path_ = root / (label + "_" + std::to_string(getpid()) + "_" + std::to_string(count++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;  // A destructor must not throw; a leftover folder is harmless.
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Runs `tool` with `arguments` (already shell-quoted where needed) through the shell, its
// stdout and stderr captured in files of `scratch` (an existing folder).
inline ToolRun RunTool(const std::string& tool, const std::string& arguments,
                       const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command = tool + " " + arguments + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  ToolRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadFile(out);
  run.err = ReadFile(err);
  return run;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_TOOL_RUNNER_H_
