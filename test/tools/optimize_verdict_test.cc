// deformplan_optimize's account of a run (issue 11): the task verdicts, the travel of the
// plan and of its start, "stalled", and --seed's reproducible random start, named in the
// summary with its scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test/testing/tiny_letter_t_scene.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::ReadFile;

const char kOptimize[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";

// The tool tests' tiny letter T with the given start and only its target task (0.1 m along x).
std::string TinyScene(const std::string& guess) {
  nlohmann::json scene = nlohmann::json::parse(testing_util::TinyLetterTScene());
  scene["initial"]["guess"] = guess;
  scene["task"].erase("height");
  return scene.dump(2);
}

class OptimizeVerdict : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kOptimize)) << "build the target deformplan_optimize";
  }

  // Runs the tool on TinyScene(guess) with `flags` into dir_/out; returns the exit code and
  // keeps the tool's output in dir_/out.log.
  int Run(const std::string& guess, const std::string& out, const std::string& flags) {
    const fs::path scene = dir_ / (guess + ".json");
    std::ofstream(scene) << TinyScene(guess);
    const testing_util::ToolRun run = testing_util::RunTool(
        kOptimize, "--scene=" + scene.string() + " --out=" + (dir_ / out).string() + " " + flags,
        dir_);
    std::ofstream(dir_ / (out + ".log")) << run.out << run.err;
    return run.exit_code;
  }
  nlohmann::json Summary(const std::string& out) {
    return nlohmann::json::parse(ReadFile(dir_ / out / "summary.json"));
  }

  const testing_util::ScratchDir scratch_{"optimize_verdict"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(OptimizeVerdict, SummaryJudgesTheTaskAgainstTheDistanceAsked) {
  ASSERT_EQ(Run("static", "run", ""), 0) << ReadFile(dir_ / "run.log");
  const nlohmann::json summary = Summary("run");
  const nlohmann::json& target = summary["task_error"]["com_target"];
  EXPECT_NEAR(target["asked"].get<double>(), 0.1, 1e-12);
  const double value = target["value"].get<double>();
  EXPECT_NEAR(target["relative"].get<double>(), value / 0.1, 1e-12);
  EXPECT_EQ(target["met"].get<bool>(), value <= 0.1 * 0.1);
  EXPECT_EQ(summary["task_tolerance"].get<double>(), 0.1);
  EXPECT_EQ(summary["task_met"].get<bool>(), target["met"].get<bool>());
  EXPECT_EQ(summary["start_travel"].get<double>(), 0.0);  // The static start stays put.
  EXPECT_GE(summary["travel"].get<double>(), 0.0);
  // min_world_clearance is the smallest of trajectory.csv's clearance column.
  std::istringstream csv(ReadFile(dir_ / "run" / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.substr(line.rfind(',') + 1), "clearance");
  double lowest = std::numeric_limits<double>::infinity();
  while (std::getline(csv, line))
    lowest = std::min(lowest, std::stod(line.substr(line.rfind(',') + 1)));
  EXPECT_DOUBLE_EQ(summary["min_world_clearance"].get<double>(), lowest);
}

// A run that converges at once (tolerance 1: any fall counts as no progress) with the task
// unmet is "stalled", not "converged".
TEST_F(OptimizeVerdict, ConvergedFarFromTheTaskSaysStalled) {
  ASSERT_EQ(Run("static", "run", "--outer_iterations=4 --relative_tolerance=1 --patience=1"), 0)
      << ReadFile(dir_ / "run.log");
  const nlohmann::json summary = Summary("run");
  ASSERT_FALSE(summary["task_met"].get<bool>()) << summary.dump(2);
  EXPECT_EQ(summary["status"].get<std::string>(), "stalled");
  EXPECT_LT(summary["outer_iterations"].get<int>(), 4);
}

TEST_F(OptimizeVerdict, SeedGivesTheSameRandomRunBitForBit) {
  ASSERT_EQ(Run("random", "a", "--seed=3"), 0) << ReadFile(dir_ / "a.log");
  ASSERT_EQ(Run("random", "b", "--seed=3"), 0) << ReadFile(dir_ / "b.log");
  ASSERT_EQ(Run("random", "c", "--seed=4"), 0) << ReadFile(dir_ / "c.log");
  for (const char* file : {"start.csv", "trajectory.csv", "controller.json"})
    EXPECT_EQ(ReadFile(dir_ / "a" / file), ReadFile(dir_ / "b" / file)) << file;
  EXPECT_NE(ReadFile(dir_ / "a" / "start.csv"), ReadFile(dir_ / "c" / "start.csv"));
  // Each summary names the scene file it ran and the seed the flag set.
  EXPECT_EQ(Summary("a")["scene"].get<std::string>(), (dir_ / "random.json").string());
  EXPECT_EQ(Summary("a")["seed"].get<int>(), 3);
  EXPECT_EQ(Summary("c")["seed"].get<int>(), 4);
}

TEST_F(OptimizeVerdict, RejectsANegativeSeedNamingTheFlag) {
  EXPECT_NE(Run("random", "bad", "--seed=-1"), 0);
  EXPECT_NE(ReadFile(dir_ / "bad.log").find("--seed"), std::string::npos)
      << ReadFile(dir_ / "bad.log");
}

}  // namespace
}  // namespace deformplan
