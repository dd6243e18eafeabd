// The contact gallery's walk at small size (issue 12): the tiny letter T on the ground, asked to
// travel along x from the static start, judged by deformplan_optimize's own physical figures.
// It is the integration test of scenes/letter_t_walk.json's task kind, cheap enough to run
// with every ctest (a coarse body: 174 tets, r = 4, 16 frames of 40 ms, 60 outer iterations;
// about 5 s). The T rests on the ground (its centre of mass then at z = 0.3445 m) and is asked
// to be 0.1 m along x at the end, with the gallery scenes' physics weights.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::ReadFile;
using testing_util::RunTool;

const char kOptimize[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";

std::string TinyWalkScene() {
  return R"({
  "body": {
    "mesh": ")" DEFORMPLAN_SOURCE_DIR R"(/scenes/meshes/letter_t.obj",
    "tetrahedralization": {"method": "voxel", "resolution": 6},
    "num_modes": 4,
    "modal_derivatives": false
  },
  "environment": {"ground": {"enabled": true, "height": 0, "normal": [0, 0, 1]}, "friction": 0.8},
  "horizon": {"frames": 16, "time_step": 0.04},
  "initial": {"on_ground": true, "guess": "static"},
  "task": {
    "com_target": {"point": [0.1, 0, 0.3445], "frame": -1, "weight": 100},
    "orientation": {"weight": 1}
  },
  "solver": {"outer_iterations": 60, "lm_iterations": 5, "threads": 1},
  "weights": {"eom": 3, "dmp": 0.1, "env": 2500, "shuffle": 2500, "collision": 10, "self_collision": 1},
  "contact": {"distance_threshold": 0.01, "force_ratio": 0.01, "collision_margin": 0},
  "planar": {"normal": [0, 1, 0]}
})";
}

TEST(OptimizeWalk, TinyLetterTTravelsOnTheGroundWithoutAHandOfGod) {
  ASSERT_TRUE(fs::exists(kOptimize)) << "build the target deformplan_optimize";
  const testing_util::ScratchDir scratch("optimize_walk");
  const fs::path& dir = scratch.path();
  std::ofstream(dir / "walk.json") << TinyWalkScene();
  const testing_util::ToolRun run =
      RunTool(kOptimize, "--scene=" + (dir / "walk.json").string() + " --out=" +
                             (dir / "out").string() + " --replay=false", dir);
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(dir / "out" / "summary.json"));
  SCOPED_TRACE(summary.dump(2));
  // The issue's physical criteria, at this size.
  EXPECT_LE(summary["rigid_residual_ratio"].get<double>(), 0.02);
  EXPECT_LE(summary["max_cone_violation"].get<double>(), 1e-6);
  EXPECT_LE(summary["max_loaded_contact_distance"].get<double>(), 0.002);
  EXPECT_EQ(summary["hover_frames"].get<int>(), 0);
  // It travels most of the way, on its own: the static start does not move.
  EXPECT_EQ(summary["start_travel"].get<double>(), 0.0);
  EXPECT_GE(summary["travel"].get<double>(), 0.07);
  EXPECT_TRUE(summary["task_error"]["com_target"]["met"].get<bool>());
}

}  // namespace
}  // namespace deformplan
