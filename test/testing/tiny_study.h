// The six-run study of the sweep tests: the coarse letter T of one outer iteration (about a
// second per run), with weights.eom × solver.lm_iterations varied, plus the checks both engines'
// fault cycles share.
#ifndef DEFORMPLAN_TEST_TESTING_TINY_STUDY_H_
#define DEFORMPLAN_TEST_TESTING_TINY_STUDY_H_

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "test/testing/tiny_letter_t_scene.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace testing_util {

inline const char kSweepTool[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_sweep";

// The faults of the first attempt: run 1 aborts, run 4 hangs until its deadline.
inline const char kSweepFaults[] = "DEFORMPLAN_TEST_FAULTS=1=abort,4=hang";
// Each run's deadline: a tiny run takes about a second, the hanging one takes all of it.
inline const char kSweepDeadline[] = "--time-per-run=10s --kill_grace=1";

// Writes tiny.json and study.json into `dir`; returns the study file.
inline std::filesystem::path WriteTinyStudy(const std::filesystem::path& dir) {
  std::ofstream(dir / "tiny.json") << TinyLetterTScene();
  std::ofstream(dir / "study.json") << R"({
  "base_scene": "tiny.json",
  "overrides": {"weights.eom": [1, 3, 10], "solver.lm_iterations": "1..2"},
  "rank_by": "cost.total"
})";
  return dir / "study.json";
}

// Every file of the study's run folders with an ok result.json: path → bytes.
inline std::map<std::string, std::string> OkRunFiles(const std::filesystem::path& study) {
  std::map<std::string, std::string> files;
  for (const auto& run : std::filesystem::directory_iterator(study / "runs")) {
    if (ReadFile(run.path() / "result.json").find("\"state\": \"ok\"") == std::string::npos) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(run.path()))
      if (entry.is_regular_file()) files[entry.path().string()] = ReadFile(entry.path());
  }
  return files;
}

// How many runs OkRunFiles holds (one result.json each).
inline int OkRunCount(const std::map<std::string, std::string>& files) {
  int count = 0;
  for (const auto& entry : files)
    count += std::filesystem::path(entry.first).filename() == "result.json";
  return count;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_TINY_STUDY_H_
