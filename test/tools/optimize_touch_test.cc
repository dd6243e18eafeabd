// The touch continuation (solvers/touch_continuation.h, issue 10) at small size: the tiny letter
// T (174 tets, r = 4, 16 frames of 40 ms, 40 outer iterations; about 1 s a run) jumps from the
// ballistic start, asked for its centre of mass at 0.5 m at frame 8 and back at the end, with
// the letter T scenes' physics weights. The touch distance starts at 3 cm, three times the
// default: at the default 1 cm whether a loaded contact ends above 2 mm depended on round-off
// (4.5 mm or 1.3 mm for two orderings of the same sums), at 3 cm the f_E-step loads contacts
// about 9 mm above the ground with either. With contact.final_touch_distance 1.5 mm the loaded
// contacts end within 2 mm, with no hover frame, no larger hand of god, and the jump kept.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test/testing/tiny_letter_t_scene.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::ReadFile;
using testing_util::RunTool;

const char kOptimize[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";

// The tool tests' tiny letter T, 16 frames from the ballistic start at rest height, with the
// jump's task and the letter-T scenes' physics weights.
std::string TinyJumpScene(const std::string& final_touch_distance) {
  using Json = nlohmann::json;
  Json scene = Json::parse(testing_util::TinyLetterTScene());
  scene["horizon"]["frames"] = 16;
  scene["initial"]["translation"] = {0, 0, 0.325};
  scene["task"] = {{"height", {{"value", 0.5}, {"frame", 8}, {"weight", 30}}},
                   {"com_target", {{"point", {0, 0, 0.325}}, {"frame", -1}, {"weight", 10}}}};
  scene["weights"] = {{"eom", 3},   {"dmp", 0.1},       {"env", 2500},
                      {"shuffle", 2500}, {"collision", 10}, {"self_collision", 0}};
  scene["contact"] = {{"collision_margin", 0}, {"touch_distance", 0.03},
                      {"final_touch_distance", Json::parse(final_touch_distance)}};
  scene["planar"] = {{"normal", {0, 1, 0}}};
  scene["solver"] = {{"outer_iterations", 40}, {"lm_iterations", 10}, {"threads", 1}};
  return scene.dump(2);
}

class OptimizeTouch : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kOptimize)) << "build the target deformplan_optimize";
  }

  // Runs the tiny jump with contact.final_touch_distance = `distance`; returns its summary.
  nlohmann::json Run(const std::string& distance) {
    const fs::path scene = dir_ / ("jump_" + distance + ".json");
    std::ofstream(scene) << TinyJumpScene(distance);
    const fs::path out = dir_ / ("out_" + distance);
    const testing_util::ToolRun run = RunTool(
        kOptimize, "--scene=" + scene.string() + " --out=" + out.string() + " --replay=false",
        dir_);
    EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
    return nlohmann::json::parse(ReadFile(out / "summary.json"));
  }

  const testing_util::ScratchDir scratch_{"optimize_touch"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(OptimizeTouch, NarrowingTheTouchDistanceKeepsAJumpsLoadedContactsAtContact) {
  const nlohmann::json wide = Run("0.03");  // Final = start distance: no narrowing.
  const nlohmann::json narrowed = Run("0.0015");
  SCOPED_TRACE("wide: " + wide.dump(2) + "\nnarrowed: " + narrowed.dump(2));
  // Without the narrowing the goal is missed: the test can fail.
  EXPECT_GT(wide["max_loaded_contact_distance"].get<double>(), 0.002);
  EXPECT_LE(narrowed["max_loaded_contact_distance"].get<double>(), 0.002);
  EXPECT_EQ(narrowed["hover_frames"].get<int>(), 0);
  EXPECT_LE(narrowed["max_cone_violation"].get<double>(), 1e-6);
  // Not bought with a hand of god, and the jump is kept.
  EXPECT_LE(narrowed["rigid_residual_ratio"].get<double>(),
            wide["rigid_residual_ratio"].get<double>() * 1.05);
  EXPECT_GE(narrowed["airborne_frames"].get<int>(), 5);
  EXPECT_GE(narrowed["com_rise"].get<double>(), 0.2);
}

}  // namespace
}  // namespace deformplan
