// deformplan_plot_logs on two hand-written log.csv files, as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace deformplan {
namespace {

namespace fs = std::filesystem;

const char kPlot[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_plot_logs";

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

int RunPlot(const std::string& arguments, const fs::path& log) {
  const int status =
      std::system((std::string(kPlot) + " " + arguments + " >" + log.string() + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PlotLogsTool, DrawsOneLinePerRunAndRefusesOtherFiles) {
  ASSERT_TRUE(fs::exists(kPlot)) << "build the target deformplan_plot_logs";
  const fs::path dir = fs::path(::testing::TempDir()) / ("plot_logs_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // The event column is quoted and may hold commas; it is never read.
  std::ofstream(dir / "a.csv") << "iteration,total,eom,event\n0,100,1,\"\"\n"
                                  "1,10,1,\"tau changed; a, b\"\n2,1,0,\"\"\n";
  std::ofstream(dir / "b.csv") << "iteration,total,eom,event\n0,50,1,\"\"\n1,40,1,\"\"\n";
  ASSERT_EQ(RunPlot("--logs=" + (dir / "a.csv").string() + "," + (dir / "b.csv").string() +
                    " --labels=static,random --out=" + (dir / "fig.svg").string(),
                dir / "ok.log"),
            0)
      << ReadFile(dir / "ok.log");
  const std::string svg = ReadFile(dir / "fig.svg");
  EXPECT_NE(svg.find("static"), std::string::npos);
  EXPECT_NE(svg.find("random"), std::string::npos);
  size_t lines = 0;
  for (size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1))
    ++lines;
  EXPECT_GE(lines, 2u);

  std::ofstream(dir / "bad.csv") << "frame,t,u0\n0,0,0\n";
  EXPECT_NE(RunPlot("--logs=" + (dir / "bad.csv").string() + " --out=" + (dir / "x.svg").string(),
                dir / "bad.log"),
            0);
  EXPECT_NE(ReadFile(dir / "bad.log").find("not a deformplan_optimize log.csv"), std::string::npos)
      << ReadFile(dir / "bad.log");
  EXPECT_FALSE(fs::exists(dir / "x.svg"));
  EXPECT_NE(RunPlot("--logs=" + (dir / "a.csv").string() + " --labels=x,y --out=" +
                    (dir / "y.svg").string(),
                dir / "labels.log"),
            0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace deformplan
