// Runs the built deformplan_precompute binary as a user would.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/body/body_file.h"
#include "core/mesh/tet_mesh_stats.h"
#include "core/mesh/tetgen_tetrahedralizer.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

const char kTool[] = DEFORMPLAN_BINARY_DIR "/tools/deformplan_precompute";
const char kLetterT[] = DEFORMPLAN_SOURCE_DIR "/scenes/meshes/letter_t.obj";

using testing_util::ReadFile;
using testing_util::ToolRun;

// A fresh, empty folder per test, so "no output written" means "the folder is still empty".
class PrecomputeTool : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kTool)) << kTool << " is not built (target deformplan_precompute)";
    fs::create_directories(dir_ / "out");
  }

  // Runs the tool with `arguments` (already shell-quoted where needed).
  ToolRun Run(const std::string& arguments) const {
    return testing_util::RunTool(kTool, arguments, dir_);
  }

  std::string Out(const std::string& name) const { return (dir_ / "out" / name).string(); }
  bool OutputFolderEmpty() const { return fs::is_empty(dir_ / "out"); }

  const testing_util::ScratchDir scratch_{"precompute_tool"};
  const fs::path dir_ = scratch_.path();
};

// Flags of a small, fast run (seconds) on letter_t.obj.
std::string FastFlags() {
  return "--voxel_resolution=10 --modes=4 --max_derivatives=4 --cubature_samples=10";
}

const fs::path kInvalid = fs::path(DEFORMPLAN_ASSIMP_MODELS) / "invalid";
// The one file of invalid/ whose geometry is fine: its flaw is a missing material, which a
// geometry import never reads. It is a cube without its first face (an empty "f" line).
const fs::path kOpenCube = kInvalid / "malformed2.obj";

TEST_F(PrecomputeTool, EveryInvalidModelFailsNamingTheFileAndWritesNothing) {
  std::vector<fs::path> files = {fs::path(DEFORMPLAN_ASSIMP_MODELS) / "RAW" / "WithColor.raw"};
  for (const auto& entry : fs::directory_iterator(kInvalid)) {
    if (entry.path() != kOpenCube) files.push_back(entry.path());
  }
  ASSERT_EQ(files.size(), 15u);
  for (const fs::path& file : files) {
    const ToolRun run = Run("--mesh='" + file.string() + "' --out=" + Out("body.bin") +
                            " --summary_json=" + Out("summary.json") + " --vtk=" + Out("mesh.vtk") +
                            " " + FastFlags());
    EXPECT_NE(run.exit_code, 0) << file;
    EXPECT_NE(run.err.find(file.filename().string()), std::string::npos) << file << ": " << run.err;
    EXPECT_TRUE(OutputFolderEmpty()) << file;
  }
}

TEST_F(PrecomputeTool, AnOpenCubeFailsTetGenButNotTheRobustVoxelPath) {
  const std::string common = "--mesh=" + kOpenCube.string() + " --out=" + Out("body.bin") +
                             " --summary_json=" + Out("summary.json") + " " + FastFlags();
  if (kTetGenAvailable) {  // TetGen needs a closed manifold: a clear error, no output.
    const ToolRun tetgen = Run(common + " --tet_method=tetgen");
    EXPECT_NE(tetgen.exit_code, 0);
    EXPECT_NE(tetgen.err.find("tetrahedralize failed"), std::string::npos) << tetgen.err;
    EXPECT_TRUE(OutputFolderEmpty());
  }

  const ToolRun voxel = Run(common + " --tet_method=voxel");
  ASSERT_EQ(voxel.exit_code, 0) << voxel.err;
  const nlohmann::json json = nlohmann::json::parse(ReadFile(Out("summary.json")));
  EXPECT_FALSE(json["surface_closed"].get<bool>());
  EXPECT_EQ(json["surface"]["boundary_edges"].get<int>(), 4);
  EXPECT_TRUE(LoadBody(Out("body.bin")).ok());
}

TEST_F(PrecomputeTool, BadFlagValuesFailNamingTheFlag) {
  const std::string common = "--mesh=" + std::string(kLetterT) + " --out=" + Out("body.bin") +
                             " --summary_json=" + Out("summary.json") + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--poisson_ratio=0.7", "--poisson_ratio=0.7"},
      {"--modes=0", "--modes=0"},
      {"--density=-5", "--density=-5"},
      {"--voxel_resolution=0", "--voxel_resolution=0"},
      {"--tet_method=marching", "--tet_method=marching"},
      {"--cubature_tolerance=2", "--cubature_tolerance=2"},
      {"--height=1 --scale=2", "mutually exclusive"},
      {"--height=-1", "--height=-1"},
      {"--height_axis=w", "--height_axis=w"},
      {"--vtk=" + Out("mesh.txt"), "--vtk="},
  };
  for (const auto& [flags, expected] : cases) {
    const ToolRun run = Run(common + flags);
    EXPECT_NE(run.exit_code, 0) << flags;
    EXPECT_NE(run.err.find(expected), std::string::npos) << flags << ": " << run.err;
    EXPECT_TRUE(OutputFolderEmpty()) << flags;
  }
  EXPECT_NE(Run("--out=" + Out("body.bin")).err.find("--mesh is required"), std::string::npos);
  EXPECT_NE(Run("--mesh=" + std::string(kLetterT)).err.find("--out is required"),
            std::string::npos);
  // Missing output folders are created only once every flag is valid.
  const ToolRun bad_flag = Run("--mesh=" + std::string(kLetterT) + " --out=" +
                               Out("no/such/folder/body.bin") + " --modes=0");
  EXPECT_NE(bad_flag.exit_code, 0);
  EXPECT_NE(bad_flag.err.find("--modes=0"), std::string::npos) << bad_flag.err;
  EXPECT_TRUE(OutputFolderEmpty());
}

TEST_F(PrecomputeTool, AnOutputFolderThatCannotBeCreatedFailsNamingTheFlagAndFolder) {
  const fs::path blocker = dir_ / "blocker";  // A file where a folder of --out would go.
  std::ofstream(blocker) << "not a folder";
  const fs::path folder = blocker / "sub";
  const ToolRun run = Run("--mesh=" + std::string(kLetterT) + " --out=" +
                          (folder / "body.bin").string() + " " + FastFlags());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--out="), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("cannot create the folder " + folder.string()), std::string::npos)
      << run.err;
  EXPECT_TRUE(fs::is_regular_file(blocker));
}

// The body goes into folders that do not exist yet: the tool creates them.
TEST_F(PrecomputeTool, LetterTWritesALoadableBodyAndTheSummaryJson) {
  constexpr double kDensity = 640.0;
  const std::string body_path = Out("bodies/letter_t/letter_t.body");
  const ToolRun run = Run("--mesh=" + std::string(kLetterT) + " --out=" + body_path +
                          " --summary_json=" + Out("summary.json") +
                          " --vtk=" + Out("letter_t.vtu") + " --density=640 " + FastFlags());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("mass_kg"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("frequencies_hz"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(Out("letter_t.vtu")));

  const StatusOr<Body> body = LoadBody(body_path);
  ASSERT_TRUE(body.ok()) << body.status().message();
  EXPECT_EQ(body.value().modes.cols(), 4);
  EXPECT_EQ(body.value().material.density, kDensity);
  EXPECT_EQ(body.value().source_mesh, kLetterT);
  ASSERT_EQ(body.value().cubature.size(), 2u);

  const nlohmann::json json = nlohmann::json::parse(ReadFile(Out("summary.json")));
  for (const char* key : {"vertices", "tets", "volume_m3", "mass_kg", "surface_closed",
                          "frequencies_hz", "surface", "timings_s", "cubature"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["vertices"].get<int>(), body.value().mesh.num_vertices());
  EXPECT_EQ(json["tets"].get<int>(), body.value().mesh.num_tets());
  EXPECT_TRUE(json["surface_closed"].get<bool>());
  EXPECT_EQ(json["surface"]["boundary_edges"].get<int>(), 0);
  EXPECT_EQ(json["rigid_modes"].get<int>(), 6);

  const std::vector<double> hz = json["frequencies_hz"].get<std::vector<double>>();
  ASSERT_EQ(hz.size(), 4u);  // The 6 rigid modes are excluded.
  EXPECT_GT(hz[0], 0.0);
  for (size_t k = 1; k < hz.size(); ++k) EXPECT_GE(hz[k], hz[k - 1]);
  for (size_t k = 0; k < hz.size(); ++k) {
    EXPECT_NEAR(std::pow(2 * M_PI * hz[k], 2), body.value().eigenvalues(k),
                1e-6 * body.value().eigenvalues(k));
  }

  // Volume from the stored mesh; mass = density × volume. The kept voxels cover the closed
  // surface, so they hold at least its enclosed volume.
  const double volume = json["volume_m3"].get<double>();
  EXPECT_NEAR(volume, ComputeTetMeshStats(body.value().mesh).total_volume, 1e-12);
  EXPECT_NEAR(json["mass_kg"].get<double>(), kDensity * volume, 1e-9 * kDensity * volume);
  ASSERT_TRUE(json["surface"].contains("signed_volume_m3"));
  EXPECT_GE(volume, json["surface"]["signed_volume_m3"].get<double>());

  for (const char* set : {"reconstruction", "kinetic"}) {
    ASSERT_TRUE(json["cubature"].contains(set)) << set;
    const double fraction = json["cubature"][set]["fraction"].get<double>();
    EXPECT_GT(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    EXPECT_TRUE(json["cubature"][set]["heldout_error"].is_number()) << set;
  }
  for (const char* stage : {"import", "tetrahedralize", "fem", "modes", "modal_derivatives",
                            "extended_basis", "cubature", "serialize"}) {
    EXPECT_TRUE(json["timings_s"].contains(stage)) << stage;
  }
}

}  // namespace
}  // namespace deformplan
