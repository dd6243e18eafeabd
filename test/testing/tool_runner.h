// Running a built tool binary as a user would, for the tests of test/tools/.
#ifndef DEFORMPLAN_TEST_TESTING_TOOL_RUNNER_H_
#define DEFORMPLAN_TEST_TESTING_TOOL_RUNNER_H_

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test/testing/scratch_dir.h"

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
