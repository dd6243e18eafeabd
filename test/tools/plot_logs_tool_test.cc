// deformplan_plot_logs on two hand-written log.csv files, as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

const char kPlot[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_plot_logs";

// The tool's exit code; its stdout and stderr go to files in `dir`, `err` receives stderr.
int RunPlot(const std::string& arguments, const fs::path& dir, std::string* err) {
  const testing_util::ToolRun run = testing_util::RunTool(kPlot, arguments, dir);
  *err = run.err;
  return run.exit_code;
}

TEST(PlotLogsTool, DrawsOneLinePerRunAndRefusesOtherFiles) {
  ASSERT_TRUE(fs::exists(kPlot)) << "build the target deformplan_plot_logs";
  const testing_util::ScratchDir scratch("plot_logs");
  const fs::path& dir = scratch.path();
  // The event column is quoted and may hold commas; it is never read.
  std::ofstream(dir / "a.csv") << "iteration,total,eom,event\n0,100,1,\"\"\n"
                                  "1,10,1,\"tau changed; a, b\"\n2,1,0,\"\"\n";
  std::ofstream(dir / "b.csv") << "iteration,total,eom,event\n0,50,1,\"\"\n1,40,1,\"\"\n";
  std::string err;
  ASSERT_EQ(RunPlot("--logs=" + (dir / "a.csv").string() + "," + (dir / "b.csv").string() +
                        " --labels=static,random --out=" + (dir / "fig.svg").string(),
                    dir, &err),
            0)
      << err;
  const std::string svg = testing_util::ReadFile(dir / "fig.svg");
  EXPECT_NE(svg.find("static"), std::string::npos);
  EXPECT_NE(svg.find("random"), std::string::npos);
  size_t lines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1))
    ++lines;
  EXPECT_GE(lines, 2u);

  std::ofstream(dir / "bad.csv") << "frame,t,u0\n0,0,0\n";
  EXPECT_NE(RunPlot("--logs=" + (dir / "bad.csv").string() + " --out=" + (dir / "x.svg").string(),
                    dir, &err),
            0);
  EXPECT_NE(err.find("not a deformplan_optimize log.csv"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "x.svg"));
  EXPECT_NE(RunPlot("--logs=" + (dir / "a.csv").string() + " --labels=x,y --out=" +
                        (dir / "y.svg").string(),
                    dir, &err),
            0);
}

}  // namespace
}  // namespace deformplan
