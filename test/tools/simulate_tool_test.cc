// Runs deformplan_optimize (whose --replay is on by default) and deformplan_simulate on a tiny
// scene as a user would: the tool replays the optimizer's controller with the same code, a
// plan that is the simulator's own output replays with zero gap, and a longer --duration runs
// past the horizon.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "test/testing/tiny_letter_t_scene.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::ReadFile;
using testing_util::RunTool;

const char kOptimize[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";
const char kSimulate[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_simulate";
constexpr int kFrames = 8;

// The rows of a trajectory.csv as numbers, the first `columns` fields of each.
std::vector<std::vector<double>> Rows(const std::string& csv, size_t columns) {
  std::vector<std::vector<double>> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // Header.
  while (std::getline(lines, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (row.size() < columns && std::getline(fields, field, ',')) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

class SimulateTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<testing_util::ScratchDir>("simulate_tool");
    dir_ = scratch_->path();
    std::ofstream(dir_ / "scene.json") << testing_util::TinyLetterTScene();
    optimize_ = RunTool(kOptimize, "--scene=" + (dir_ / "scene.json").string() +
                                       " --out=" + (dir_ / "run").string(), dir_);
  }
  static void TearDownTestSuite() { scratch_.reset(); }

  void SetUp() override {
    ASSERT_TRUE(fs::exists(kOptimize) && fs::exists(kSimulate))
        << "build the targets deformplan_optimize and deformplan_simulate";
    ASSERT_EQ(optimize_.exit_code, 0) << optimize_.err;
  }

  testing_util::ToolRun Simulate(const std::string& out, const std::string& extra) {
    return RunTool(kSimulate, "--scene=" + (dir_ / "scene.json").string() + " --controller=" +
                                  (dir_ / "run" / "controller.json").string() + " --out=" +
                                  (dir_ / out).string() + " " + extra, dir_);
  }

  inline static std::unique_ptr<testing_util::ScratchDir> scratch_;  // One for the suite.
  inline static fs::path dir_;
  static testing_util::ToolRun optimize_;
};

testing_util::ToolRun SimulateTool::optimize_;

TEST_F(SimulateTool, ReplaysTheOptimizersControllerWithTheSameCode) {
  // The plan is the optimizer's own replay (replay.csv): the simulator's output, so the gap
  // must be zero in every frame.
  const testing_util::ToolRun run =
      Simulate("sim", "--plan=" + (dir_ / "run" / "replay.csv").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(dir_ / "sim" / "summary.json"));
  EXPECT_EQ(summary["steps"], kFrames);
  // Every step meets its tolerances (a landing step of this scene did not before the De
  // Saxcé shift was iterated to its fixed point per Newton iteration).
  EXPECT_TRUE(summary["all_converged"].get<bool>()) << summary.dump();
  EXPECT_GT(summary["real_time_factor"].get<double>(), 0.0);
  EXPECT_GT(summary["frames_per_second"].get<double>(), 0.0);
  ASSERT_EQ(summary["plan"]["com_gap"].size(), static_cast<size_t>(kFrames + 1));
  EXPECT_EQ(summary["plan"]["max_com_gap"].get<double>(), 0.0);
  EXPECT_TRUE(summary.contains("longest_flight_frames"));
  // trajectory.csv holds the same numbers as replay.csv (plus the clearance column).
  const size_t columns = 2 + 4 + 6;
  const auto simulated = Rows(ReadFile(dir_ / "sim" / "trajectory.csv"), columns);
  const auto replayed = Rows(ReadFile(dir_ / "run" / "replay.csv"), columns);
  ASSERT_EQ(simulated.size(), static_cast<size_t>(kFrames + 1));
  EXPECT_EQ(simulated, replayed);
  // The optimizer's summary carries the same replay figures.
  const nlohmann::json planned = nlohmann::json::parse(ReadFile(dir_ / "run" / "summary.json"));
  EXPECT_EQ(planned["replay"]["steps"], kFrames);
  EXPECT_EQ(planned["replay"]["travel"], summary["travel"]);
}

TEST_F(SimulateTool, RunsLongerThanThePlanWithDuration) {
  const testing_util::ToolRun run = Simulate(
      "long", "--duration=0.64 --plan=" + (dir_ / "run" / "trajectory.csv").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(dir_ / "long" / "summary.json"));
  EXPECT_EQ(summary["steps"], 2 * kFrames);
  EXPECT_EQ(summary["plan"]["com_gap"].size(), static_cast<size_t>(kFrames + 1));
  EXPECT_EQ(Rows(ReadFile(dir_ / "long" / "trajectory.csv"), 1).size(),
            static_cast<size_t>(2 * kFrames + 1));
}

TEST_F(SimulateTool, RejectsAControllerOfAnotherSceneAndBadFlags) {
  std::ofstream(dir_ / "wrong.json")
      << R"({"kind": "periodic", "num_neurons": 3, "num_outputs": 4, "parameters": []})";
  testing_util::ToolRun run = RunTool(
      kSimulate, "--scene=" + (dir_ / "scene.json").string() + " --controller=" +
                     (dir_ / "wrong.json").string() + " --out=" + (dir_ / "bad").string(), dir_);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("wrong.json: num_neurons = 3"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "summary.json"));
  run = Simulate("bad", "--duration=-1");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--duration=-1"), std::string::npos) << run.err;
  run = RunTool(kSimulate, "--out=" + (dir_ / "bad").string(), dir_);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--scene is required"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace deformplan
