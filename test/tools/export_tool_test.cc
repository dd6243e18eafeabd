// Runs deformplan_optimize --export=all and deformplan_export on a tiny scene as a user would,
// reads every format back, and opens report.html in headless chromium.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tiny_gltf.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include "test/testing/tiny_letter_t_scene.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

const char kOptimize[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_optimize";
const char kExport[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_export";
const char kCheckReport[] = DEFORMPLAN_SOURCE_DIR "/tools/report/check_report.mjs";
constexpr int kFrames = 8;  // T; the files hold T + 1 frames.

using testing_util::ReadFile;

// Runs `command` with stdout and stderr into `log`; returns the exit code.
int RunCommand(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " >" + log.string() + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ExportTool : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<testing_util::ScratchDir>("export_tool");
    dir_ = scratch_->path();
    std::ofstream(dir_ / "scene.json") << testing_util::TinyLetterTScene();
    run_exit_code_ =
        RunCommand(std::string(kOptimize) + " --scene=" + (dir_ / "scene.json").string() +
                       " --out=" + (dir_ / "run").string() + " --export=all",
                   dir_ / "optimize.log");
  }
  static void TearDownTestSuite() { scratch_.reset(); }

  void SetUp() override {
    ASSERT_TRUE(fs::exists(kOptimize) && fs::exists(kExport))
        << "build the targets deformplan_optimize and deformplan_export";
    ASSERT_EQ(run_exit_code_, 0) << ReadFile(dir_ / "optimize.log");
  }

  inline static std::unique_ptr<testing_util::ScratchDir> scratch_;  // One for the suite.
  inline static fs::path dir_;
  static int run_exit_code_;
};

int ExportTool::run_exit_code_ = -1;

TEST_F(ExportTool, OptimizeWritesEveryFormatWithEveryFrame) {
  const fs::path run = dir_ / "run";
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  // From memory: Debian's libtinygltf has no file-system callbacks set by default.
  const std::string glb = ReadFile(run / "animation.glb");
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn,
                                          reinterpret_cast<const unsigned char*>(glb.data()),
                                          static_cast<unsigned>(glb.size())))
      << err;
  EXPECT_EQ(model.animations.at(0).channels.size(), static_cast<size_t>(kFrames + 1));
  EXPECT_EQ(model.scenes.at(0).extras.Get("deformplan_frames").GetNumberAsInt(), kFrames + 1);

  for (int i = 0; i <= kFrames; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d", i);
    EXPECT_TRUE(fs::exists(run / "obj" / (std::string(name) + ".obj"))) << name;
    EXPECT_TRUE(fs::exists(run / "vtu" / (std::string(name) + ".vtu"))) << name;
  }
  EXPECT_FALSE(fs::exists(run / "obj" / "frame_0009.obj"));
  EXPECT_TRUE(fs::exists(run / "obj" / "environment.obj"));  // The ground patch.
  const std::string pvd = ReadFile(run / "animation.pvd");
  const std::regex dataset("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  int listed = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset);
       it != std::sregex_iterator(); ++it, ++listed) {
    EXPECT_NEAR(std::stod((*it)[1]), 0.04 * listed, 1e-12);
    EXPECT_TRUE(fs::exists(run / (*it)[2].str())) << (*it)[2];
  }
  EXPECT_EQ(listed, kFrames + 1);
  // The optimizer's contact forces are in the VTU series.
  EXPECT_NE(ReadFile(run / "vtu" / "frame_0003.vtu").find("Name=\"contact_force\""),
            std::string::npos);
  const std::string report = ReadFile(run / "report.html");
  EXPECT_NE(report.find("<th>status</th>"), std::string::npos) << "no summary table";
}

TEST_F(ExportTool, ExportOfTheTrajectoryMatchesTheOptimizersExport) {
  const fs::path out = dir_ / "export";
  ASSERT_EQ(RunCommand(std::string(kExport) + " --scene=" + (dir_ / "scene.json").string() +
                           " --trajectory=" + (dir_ / "run" / "trajectory.csv").string() +
                           " --out=" + out.string() + " --format=obj,vtu",
                       dir_ / "export.log"),
            0)
      << ReadFile(dir_ / "export.log");
  for (const char* file : {"obj/frame_0000.obj", "obj/frame_0005.obj", "obj/frame_0008.obj"})
    EXPECT_EQ(ReadFile(out / file), ReadFile(dir_ / "run" / file)) << file;
  EXPECT_FALSE(fs::exists(out / "animation.glb"));
  // From a file there are no contact forces.
  EXPECT_EQ(ReadFile(out / "vtu" / "frame_0003.vtu").find("contact_force"), std::string::npos);
}

TEST_F(ExportTool, AFailingFormatWritesNoFileOfTheSet) {
  const fs::path out = dir_ / "broken";
  fs::create_directories(out);
  std::ofstream(out / "summary.json") << "{ not json";
  EXPECT_NE(RunCommand(std::string(kExport) + " --scene=" + (dir_ / "scene.json").string() +
                           " --trajectory=" + (dir_ / "run" / "trajectory.csv").string() +
                           " --out=" + out.string() + " --format=glb,report",
                       dir_ / "broken.log"),
            0);
  EXPECT_NE(ReadFile(dir_ / "broken.log").find("summary.json: not valid JSON"), std::string::npos)
      << ReadFile(dir_ / "broken.log");
  EXPECT_FALSE(fs::exists(out / "animation.glb"));
  EXPECT_FALSE(fs::exists(out / "report.html"));
}

TEST_F(ExportTool, RejectsAnUnknownFormat) {
  const fs::path out = dir_ / "unknown";
  EXPECT_NE(RunCommand(std::string(kExport) + " --scene=" + (dir_ / "scene.json").string() +
                           " --trajectory=" + (dir_ / "run" / "trajectory.csv").string() +
                           " --out=" + out.string() + " --format=glb,png",
                       dir_ / "unknown.log"),
            0);
  EXPECT_NE(ReadFile(dir_ / "unknown.log").find("--format=glb,png: 'png' is not one of"),
            std::string::npos)
      << ReadFile(dir_ / "unknown.log");
  EXPECT_FALSE(fs::exists(out));
}

// The page in a real browser: loads from disk without console errors or network requests,
// plays kFrames + 1 frames, and shows the body.
TEST_F(ExportTool, ReportPageWorksInHeadlessChromium) {
  if (!fs::exists("/usr/bin/chromium")) GTEST_SKIP() << "chromium is not installed";
  if (std::system("command -v node >/dev/null 2>&1") != 0) GTEST_SKIP() << "node is not installed";
  ASSERT_TRUE(fs::exists(DEFORMPLAN_SOURCE_DIR "/tools/report/node_modules/playwright-core"))
      << "run tools/install_deps.sh (npm ci in tools/report)";
  const fs::path log = dir_ / "browser.log";
  const int code =
      RunCommand(std::string("node ") + kCheckReport + " " +
                     (dir_ / "run" / "report.html").string() + " " + std::to_string(kFrames + 1),
                 log);
  EXPECT_EQ(code, 0) << ReadFile(log);
}

}  // namespace
}  // namespace deformplan
