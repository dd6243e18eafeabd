// Runs deformplan_optimize (one outer iteration) and deformplan_render on a tiny scene as a
// user would: the plots, initial.on_ground, the frames, the strip and the video.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/base/run_program.h"
#include "core/render/png.h"
#include "test/testing/body_pixels.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::ReadFile;
using testing_util::RunTool;
using testing_util::ToolRun;

const std::string kBin = std::string(DEFORMPLAN_BINARY_DIR) + "/tools/";

// A 0.3 m letter T of a few dozen tets, 3 modes, 6 frames in the xz plane, resting on the
// ground from a translation that says nothing of its height.
std::string TinyScene() {
  return R"({
  "body": {"mesh": ")" DEFORMPLAN_SOURCE_DIR R"(/scenes/meshes/letter_t.obj", "size": 0.3,
           "tetrahedralization": {"resolution": 6}, "num_modes": 3, "modal_derivatives": false},
  "horizon": {"frames": 6, "time_step": 0.05},
  "initial": {"translation": [0, 0, 0], "on_ground": true},
  "task": {"com_target": {"point": [0.05, 0, 0.1]}},
  "solver": {"outer_iterations": 1, "lm_iterations": 2, "threads": 1},
  "planar": {"normal": [0, 1, 0]}
})";
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

class RenderTool : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(dir_ / "scene.json") << TinyScene(); }

  // Plans the tiny scene (once per test) and returns start.csv with c_x moved by `step` per
  // frame, written to moved.csv: a motion along +x whose direction the test knows. With
  // `frames` beyond the horizon's 7 the last start pose goes on moving (a longer replay).
  std::string PlanAndMove(double step, int frames = 7) {
    const ToolRun plan = RunTool(kBin + "deformplan_optimize",
                                 "--scene=" + (dir_ / "scene.json").string() +
                                     " --out=" + (dir_ / "run").string(),
                                 dir_);
    EXPECT_EQ(plan.exit_code, 0) << plan.err;
    std::istringstream start(ReadFile(dir_ / "run" / "start.csv"));
    std::string header;
    std::getline(start, header);
    const std::vector<std::string> names = Split(header);
    const int cx = static_cast<int>(std::find(names.begin(), names.end(), "c_x") - names.begin());
    const int cz = cx + 2;
    EXPECT_LT(cz, static_cast<int>(names.size()));
    std::ostringstream moved;
    moved.precision(17);
    moved << header << "\n";
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(start, line);) rows.push_back(Split(line));
    EXPECT_EQ(rows.size(), 7u);
    for (int frame = 0; frame < frames; ++frame) {
      std::vector<std::string> f = rows[std::min<size_t>(frame, rows.size() - 1)];
      // initial.on_ground lifted the body off translation z = 0.
      EXPECT_GT(std::stod(f[cz]), 0.02) << "frame " << frame;
      f[0] = std::to_string(frame);
      f[1] = std::to_string(0.05 * frame);
      f[cx] = std::to_string(std::stod(f[cx]) + step * frame);
      for (size_t k = 0; k < f.size(); ++k) moved << (k ? "," : "") << f[k];
      moved << "\n";
    }
    const fs::path path = dir_ / "moved.csv";
    std::ofstream(path) << moved.str();
    return path.string();
  }

  RgbImage Png(const fs::path& path) {
    StatusOr<RgbImage> image = DecodePng(ReadFile(path), path.string());
    EXPECT_TRUE(image.ok()) << image.status().message();
    return image.ok() ? image.value() : RgbImage();
  }

  const testing_util::ScratchDir scratch_{"render_tool"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(RenderTool, OptimizerWritesOnePolylinePerCostTermAndTheControlPlot) {
  PlanAndMove(0);
  const std::string costs = ReadFile(dir_ / "run" / "plot_costs.svg");
  EXPECT_THAT(costs, testing::HasSubstr("data-series=\"total\""));
  EXPECT_THAT(costs, testing::HasSubstr("data-series=\"com_target\""));
  const std::string controls = ReadFile(dir_ / "run" / "plot_controls.svg");
  EXPECT_THAT(controls, testing::HasSubstr("<polyline"));
}

TEST_F(RenderTool, FramesShowTheBodyMovingAsItsCentreOfMassDoes) {
  const std::string trajectory = PlanAndMove(0.04);
  const fs::path out = dir_ / "render";
  const ToolRun run =
      RunTool(kBin + "deformplan_render",
              "--scene=" + (dir_ / "scene.json").string() + " --trajectory=" + trajectory +
                  " --out=" + out.string() +
                  " --width=160 --height=120 --strip=3 --strip_height=60 "
                  "--ffmpeg=/nonexistent/ffmpeg",
              dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, testing::HasSubstr("ffmpeg not found"));
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  for (int i = 0; i <= 6; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d.png", i);
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  const RgbImage first = Png(out / "frame_0000.png");
  const RgbImage last = Png(out / "frame_0006.png");
  EXPECT_EQ(first.width, 160);
  EXPECT_EQ(first.height, 120);
  const testing_util::BodyPixels a = testing_util::FindBody(first);
  const testing_util::BodyPixels b = testing_util::FindBody(last);
  ASSERT_GT(a.count, 20);
  ASSERT_GT(b.count, 20);
  // Seen from −y with z up, +x is to the right: 0.24 m of travel moves the body right.
  EXPECT_GT(b.centroid.x() - a.centroid.x(), 5);
  EXPECT_LT(std::abs(b.centroid.y() - a.centroid.y()), 0.5 * (b.centroid.x() - a.centroid.x()));

  const RgbImage strip = Png(out / "strip.png");
  EXPECT_EQ(strip.height, 60);
  EXPECT_EQ(strip.width, 3 * 80 + 2 * 2);  // three 80 x 60 frames, 2-pixel gaps
}

// A trajectory three times the horizon long (a deformplan_simulate --duration replay) is
// rendered whole, every frame, with the camera framing the whole path: the body is in view at
// the first and the last frame, and farther right at the last than at the horizon's end.
TEST_F(RenderTool, RendersATrajectoryLongerThanTheHorizonWhole) {
  const std::string trajectory = PlanAndMove(0.04, 21);
  const fs::path out = dir_ / "long";
  const ToolRun run = RunTool(kBin + "deformplan_render",
                              "--scene=" + (dir_ / "scene.json").string() +
                                  " --trajectory=" + trajectory + " --out=" + out.string() +
                                  " --width=160 --height=120 --mp4=false --strip=3 "
                                  "--strip_height=60",
                              dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, testing::HasSubstr("21 frames of 160 x 120"));
  EXPECT_THAT(run.out, testing::HasSubstr("strip.png: frames 0 10 20"));
  EXPECT_FALSE(fs::exists(out / "frame_0021.png"));
  const testing_util::BodyPixels first = testing_util::FindBody(Png(out / "frame_0000.png"));
  const testing_util::BodyPixels horizon = testing_util::FindBody(Png(out / "frame_0006.png"));
  const testing_util::BodyPixels last = testing_util::FindBody(Png(out / "frame_0020.png"));
  ASSERT_GT(first.count, 20);
  ASSERT_GT(last.count, 20);
  EXPECT_GT(last.centroid.x() - horizon.centroid.x(), 5);
  EXPECT_GT(horizon.centroid.x() - first.centroid.x(), 1);
}

TEST_F(RenderTool, DrawsTheOptimizersContactForcesAsArrows) {
  PlanAndMove(0);
  const fs::path run = dir_ / "run";
  ASSERT_TRUE(fs::exists(run / "contact_forces.csv"));
  const std::string common = "--scene=" + (dir_ / "scene.json").string() + " --trajectory=" +
                             (run / "trajectory.csv").string() +
                             " --width=160 --height=120 --mp4=false --path=false";
  ASSERT_EQ(RunTool(kBin + "deformplan_render", common + " --out=" + (dir_ / "plain").string(), dir_).exit_code, 0);
  const ToolRun arrows = RunTool(kBin + "deformplan_render",
                                 common + " --out=" + (dir_ / "arrows").string() +
                                     " --forces=" + (run / "contact_forces.csv").string(),
                                 dir_);
  ASSERT_EQ(arrows.exit_code, 0) << arrows.err;
  // The body rests on the ground at frame 1, so the optimizer loads contacts there.
  const RgbImage plain = Png(dir_ / "plain" / "frame_0001.png");
  const RgbImage drawn = Png(dir_ / "arrows" / "frame_0001.png");
  int red = 0;
  for (int y = 0; y < drawn.height; ++y)
    for (int x = 0; x < drawn.width; ++x) {
      const std::uint8_t* p = drawn.at(x, y);
      if (p[0] > p[1] + 100 && p[0] > p[2] + 100 && p[0] != plain.at(x, y)[0]) ++red;
    }
  EXPECT_GT(red, 10);
}

TEST_F(RenderTool, MakesAnMp4WhenFfmpegIsInstalled) {
  if (FindProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string trajectory = PlanAndMove(0.02);
  const fs::path out = dir_ / "video";
  const ToolRun run = RunTool(kBin + "deformplan_render",
                              "--scene=" + (dir_ / "scene.json").string() +
                                  " --trajectory=" + trajectory + " --out=" + out.string() +
                                  " --width=161 --height=90",  // odd width: padded for yuv420p
                              dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(fs::exists(out / "video.mp4"));
  EXPECT_GT(fs::file_size(out / "video.mp4"), 1000u);
}

TEST_F(RenderTool, NamesABadFlagValue) {
  const ToolRun run = RunTool(kBin + "deformplan_render",
                              "--scene=" + (dir_ / "scene.json").string() +
                                  " --trajectory=x.csv --out=" + (dir_ / "o").string() +
                                  " --camera_eye=1,2",
                              dir_);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, testing::HasSubstr("--camera_eye=1,2"));
  const ToolRun missing = RunTool(kBin + "deformplan_render", "--scene=" + (dir_ / "scene.json").string() +
                                  " --trajectory=" + (dir_ / "none.csv").string() + " --out=" + (dir_ / "o").string(), dir_);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_THAT(missing.err, testing::HasSubstr("--trajectory"));
}

}  // namespace
}  // namespace deformplan
