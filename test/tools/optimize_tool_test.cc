// deformplan_optimize on hostile input, as a user would run it: each refusal names the problem
// (key, flag, file) and leaves no output file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::RunTool;
using testing_util::ToolRun;

const char kOptimize[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";
const char kPrecompute[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_precompute";
const std::string kLetterT = DEFORMPLAN_SOURCE_DIR "/scenes/meshes/letter_t.obj";

// The letter T, coarse and short; `translation` and `num_modes` vary per test.
std::string Scene(const std::string& translation, int num_modes) {
  return R"({"body": {"mesh": ")" + kLetterT + R"(", "tetrahedralization": {"resolution": 6},
    "num_modes": )" + std::to_string(num_modes) + R"(, "modal_derivatives": false},
  "horizon": {"frames": 6, "time_step": 0.04},
  "initial": {"translation": )" + translation + R"(},
  "task": {"com_target": {"point": [0.1, 0, 0.4], "frame": -1, "weight": 1}},
  "solver": {"outer_iterations": 1, "lm_iterations": 2, "threads": 1}})";
}

class OptimizeTool : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kOptimize) && fs::exists(kPrecompute))
        << "build the targets deformplan_optimize and deformplan_precompute";
    fs::create_directories(dir_ / "out");
  }

  ToolRun Optimize(const std::string& scene, const std::string& flags = "") {
    std::ofstream(dir_ / "scene.json") << scene;
    return RunTool(kOptimize, "--scene=" + (dir_ / "scene.json").string() +
                                  " --out=" + (dir_ / "out").string() + " " + flags,
                   dir_);
  }

  const testing_util::ScratchDir scratch_{"optimize_tool"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(OptimizeTool, AnExtremeInitialTranslationIsRefusedNamingTheKey) {
  const ToolRun run = Optimize(Scene("[1e300, 0, 0.4]", 4));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("initial.translation = [1e+300,0,0.4]: expected components in "
                         "[-10000, 10000]"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(OptimizeTool, AFolderNamedSummaryJsonWritesNoOutputAndSaysItIsAFolder) {
  fs::create_directory(dir_ / "out" / "summary.json");
  const ToolRun run = Optimize(Scene("[0, 0, 0.4]", 4));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("summary.json: is a folder, not a file; no file of this output set"),
            std::string::npos)
      << run.err;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "out")) files += entry.is_regular_file();
  EXPECT_EQ(files, 0);
}

TEST_F(OptimizeTool, ABodyWithOtherModesIsRefusedNamingBoth) {
  const fs::path body = dir_ / "t.body";
  const ToolRun precompute =
      RunTool(kPrecompute, "--mesh=" + kLetterT + " --voxel_resolution=6 --modes=4 "
                           "--modal_derivatives=false --cubature=false --out=" + body.string(),
              dir_);
  ASSERT_EQ(precompute.exit_code, 0) << precompute.err;
  const ToolRun run = Optimize(Scene("[0, 0, 0.4]", 5), "--body=" + body.string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--body: " + body.string() + " does not match the scene: it has 4 "
                         "modes, the scene's body.num_modes = 5"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(OptimizeTool, APlanBeyondTheMemoryLimitIsRefusedWithTheEstimate) {
  std::string scene = Scene("[0, 0, 0.4]", 4);
  const std::string six = "\"frames\": 6";
  scene.replace(scene.find(six), six.size(), "\"frames\": 60");
  const ToolRun run = Optimize(scene, "--max_memory_gb=0.001");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("horizon.frames = 60: the plan's objective needs about"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("GB, more than the 0.001 GB memory limit (--max_memory_gb)"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace deformplan
