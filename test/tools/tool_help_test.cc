// Every tool's --help lists the tool's own flags, not the forty of glog and gflags.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

struct ToolFlags {
  const char* tool;
  std::vector<std::string> own;  // Flags the tool defines.
};

std::vector<ToolFlags> Tools() {
  return {{"deformplan_precompute", {"mesh", "out", "modes", "tet_method", "vtk"}},
          {"deformplan_make_fish", {"out", "rings", "segments"}},
          {"deformplan_make_sphere", {"out", "radius", "rings", "segments"}},
          {"deformplan_optimize", {"scene", "out", "body", "outer_iterations", "helpscene", "seed",
                                   "checkpoint_every", "resume"}},
          {"deformplan_plot_logs", {"logs", "labels", "out", "title"}},
          {"deformplan_export", {"scene", "trajectory", "out", "format"}},
          {"deformplan_render", {"scene", "trajectory", "out", "width", "strip", "ffmpeg"}},
          {"deformplan_sweep", {"out", "jobs", "time_per_run", "engine", "sbatch_arg", "dry_run"}},
          {"deformplan_bench", {"suite", "out", "work", "quick", "controllers"}},
          {"deformplan_simulate", {"scene", "controller", "out", "duration", "plan", "body",
                                   "model", "drag"}},
          {"deformplan_stroke", {"scene", "out", "period", "power_fraction", "amplitude",
                                 "phase_step", "modes", "signs", "inertial", "body", "drag"}}};
}

TEST(ToolHelp, ListsTheToolsOwnFlagsAndNotGlogs) {
  const testing_util::ScratchDir scratch_dir("tool_help");
  const fs::path& scratch = scratch_dir.path();
  for (const ToolFlags& t : Tools()) {
    const std::string path = std::string(DEFORMPLAN_BINARY_DIR) + "/tools/" + t.tool;
    ASSERT_TRUE(fs::exists(path)) << path << " is not built";
    for (const char* help : {"--help", "-h"}) {
      const testing_util::ToolRun run = testing_util::RunTool(path, help, scratch);
      EXPECT_EQ(run.exit_code, 0) << t.tool << " " << help << ": " << run.err;
      EXPECT_THAT(run.out, testing::HasSubstr(std::string(t.tool) + " ")) << t.tool;  // usage
      for (const std::string& flag : t.own)
        EXPECT_THAT(run.out, testing::HasSubstr("--" + flag + " (")) << t.tool << " " << flag;
      for (const char* foreign : {"logtostderr", "minloglevel", "flagfile", "tryfromenv", "v ("})
        EXPECT_THAT(run.out, testing::Not(testing::HasSubstr("--" + std::string(foreign))))
            << t.tool << " lists " << foreign;
      EXPECT_THAT(run.out, testing::HasSubstr("--helpfull"));
    }
    // --helpfull still lists everything, glog's flags included (gflags exits 1 after help).
    const testing_util::ToolRun full = testing_util::RunTool(path, "--helpfull", scratch);
    EXPECT_THAT(full.out + full.err, testing::HasSubstr("logtostderr")) << t.tool;
  }
}

}  // namespace
}  // namespace deformplan
