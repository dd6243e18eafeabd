#include "core/mesh/mesh_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace deformplan {
namespace {

using ::testing::HasSubstr;

const std::string kModels = DEFORMPLAN_ASSIMP_MODELS;

// A scratch folder for hand-made bad files, removed with the test.
class ScratchDir {
 public:
  ScratchDir()
      : path_(std::filesystem::temp_directory_path() /
              ("deformplan_mesh_import_" + std::to_string(getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& contents) const {
    const std::string file = (path_ / name).string();
    std::ofstream(file, std::ios::binary) << contents;
    return file;
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// Expects an import failure whose message names the file.
void ExpectFailureNaming(const std::string& path, const std::string& reason = "") {
  const StatusOr<ImportedMesh> result = ImportSurfaceMesh(path);
  ASSERT_FALSE(result.ok()) << path << " loaded unexpectedly";
  EXPECT_THAT(result.status().message(), HasSubstr(path));
  if (!reason.empty()) {
    EXPECT_THAT(result.status().message(), HasSubstr(reason));
  }
  LOG(INFO) << result.status().message();
}

TEST(MeshImport, BoxIsClosedWithUnitVolume) {
  const StatusOr<ImportedMesh> box = ImportSurfaceMesh(kModels + "/OBJ/box.obj");
  ASSERT_TRUE(box.ok()) << box.status().message();
  const MeshTopology& t = box.value().report.topology;
  EXPECT_EQ(box.value().mesh.num_vertices(), 8);
  EXPECT_EQ(box.value().mesh.num_triangles(), 12);
  EXPECT_EQ(t.num_vertices, 8);
  EXPECT_EQ(t.num_triangles, 12);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.num_components, 1);
  ASSERT_TRUE(t.signed_volume.has_value());
  // box.obj is the cube [-0.5, 0.5]^3 written with six decimals.
  EXPECT_NEAR(*t.signed_volume, 1.0, 1e-5);
  EXPECT_NEAR(t.bbox_diagonal(), std::sqrt(3.0), 1e-5);
}

TEST(MeshImport, ClosedModelsFromTheBuildNotes) {
  for (const char* name : {"X/anim_test.x", "3DS/fels.3ds"}) {
    const StatusOr<ImportedMesh> m = ImportSurfaceMesh(kModels + "/" + name);
    ASSERT_TRUE(m.ok()) << m.status().message();
    const MeshTopology& t = m.value().report.topology;
    EXPECT_TRUE(t.closed) << name << "\n" << MeshTopologySummary(t);
    EXPECT_EQ(t.num_components, 1) << name;
    EXPECT_EQ(t.num_misoriented_edges, 0) << name;
    // Euler characteristic of a sphere-like (genus 0) closed surface.
    EXPECT_EQ(t.num_vertices - t.num_edges + t.num_triangles, 2) << name;
    ASSERT_TRUE(t.signed_volume.has_value());
    EXPECT_GT(*t.signed_volume, 0) << name;
  }
}

TEST(MeshImport, SpiderBoundaryIsCountedAfterTheWeld) {
  // spider.obj repeats 40 of its 762 vertex positions (762 -> 722 after the weld) and has 56
  // triangles with a repeated corner. On the file's own indices it has 96 boundary edges;
  // welding joins 24 of them, leaving 72 (also found by an independent script).
  const StatusOr<ImportedMesh> m = ImportSurfaceMesh(kModels + "/OBJ/spider.obj");
  ASSERT_TRUE(m.ok()) << m.status().message();
  const MeshImportReport& r = m.value().report;
  EXPECT_EQ(r.num_raw_triangles, 1368);
  EXPECT_EQ(r.weld.num_repeated_index_triangles, 56);
  EXPECT_EQ(r.topology.num_vertices, 722);
  EXPECT_EQ(r.topology.num_triangles, 1312);
  EXPECT_EQ(r.topology.num_boundary_edges, 72);
  EXPECT_EQ(r.topology.num_nonmanifold_edges, 0);
  EXPECT_EQ(r.topology.num_components, 18);
}

TEST(MeshImport, OpenMultiPartModelsReportTheirBoundary) {
  for (const char* name : {"OBJ/spider.obj", "OBJ/WusonOBJ.obj"}) {
    const StatusOr<ImportedMesh> m = ImportSurfaceMesh(kModels + "/" + name);
    ASSERT_TRUE(m.ok()) << m.status().message();
    const MeshImportReport& r = m.value().report;
    LOG(INFO) << name << ": " << r.num_meshes << " meshes, " << r.num_raw_vertices
              << " raw vertices, " << r.num_raw_triangles << " raw triangles, merged "
              << r.weld.num_merged_vertices << ", dropped " << r.weld.num_dropped_triangles()
              << "\n"
              << MeshTopologySummary(r.topology);
    EXPECT_FALSE(r.topology.closed) << name;
    EXPECT_GT(r.topology.num_boundary_edges, 0) << name;
    EXPECT_FALSE(r.topology.signed_volume.has_value()) << name;
    EXPECT_GT(r.topology.num_components, 1) << name;
  }
}

TEST(MeshImport, EveryInvalidTestModelFailsNamingTheFile) {
  // malformed2.obj's only flaw is a missing material, which a geometry import never reads; its
  // geometry is a cube without its first face (an empty "f" line). It loads, and must show as
  // open. Everything else in the folder must fail.
  const std::string kMissingMaterial = kModels + "/invalid/malformed2.obj";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kModels + "/invalid")) {
    if (entry.path() == kMissingMaterial) continue;
    ExpectFailureNaming(entry.path().string());
    ++count;
  }
  EXPECT_EQ(count, 14);

  const StatusOr<ImportedMesh> open_cube = ImportSurfaceMesh(kMissingMaterial);
  ASSERT_TRUE(open_cube.ok()) << open_cube.status().message();
  const MeshTopology& t = open_cube.value().report.topology;
  EXPECT_EQ(t.num_triangles, 10);
  EXPECT_EQ(t.num_boundary_edges, 4);
  EXPECT_FALSE(t.closed);
}

TEST(MeshImport, ImporterCrashesBecomeErrors) {
  // Debian's assimp 5.2 segfaults in its RAW reader on these.
  ExpectFailureNaming(kModels + "/RAW/WithColor.raw", "the importer crashed (signal 11");
  ExpectFailureNaming(kModels + "/RAW/WithTexture.raw", "the importer crashed (signal 11");
}

TEST(MeshImport, OpenGexFilesWithCamerasLoadOnceCamerasAreRemoved) {
  // With cameras kept, PreTransformVertices aborts on these (ai_assert "nullptr != nd").
  const StatusOr<ImportedMesh> camera = ImportSurfaceMesh(kModels + "/OpenGEX/camera.ogex");
  ASSERT_TRUE(camera.ok()) << camera.status().message();
  const MeshTopology& t = camera.value().report.topology;
  EXPECT_EQ(t.num_vertices, 8);
  EXPECT_TRUE(t.closed);
  // The file's cube has side 2; assimp applies its node transform in single precision.
  EXPECT_NEAR(*t.signed_volume, 8.0, 8.0 * 4 * std::numeric_limits<float>::epsilon());
  const StatusOr<ImportedMesh> collada = ImportSurfaceMesh(kModels + "/OpenGEX/collada.ogex");
  ASSERT_TRUE(collada.ok()) << collada.status().message();
  EXPECT_GT(collada.value().report.topology.num_triangles, 6000);
}

TEST(MeshImport, FilesystemProblemsAreCaughtBeforeTheImporter) {
  const ScratchDir dir;
  ExpectFailureNaming(dir.path() + "/missing.obj", "no such file");
  ExpectFailureNaming(dir.path(), "is a directory");
  ExpectFailureNaming(dir.Write("empty.stl", ""), "empty");
  ExpectFailureNaming("/dev/null", "not a regular file");
}

TEST(MeshImport, BadContentsFailNamingTheFile) {
  const ScratchDir dir;
  // Not a mesh at all, under a name no reader claims.
  ExpectFailureNaming(dir.Write("notes.xyz123", "shopping list: eggs, milk\n"), "assimp");
  // A good OBJ under the wrong extension: assimp trusts ".stl" and its STL reader rejects it.
  std::ifstream box(kModels + "/OBJ/box.obj");
  const std::string box_text((std::istreambuf_iterator<char>(box)), {});
  ExpectFailureNaming(dir.Write("box.stl", box_text), "STL");
  // Text where a binary format is expected by extension.
  ExpectFailureNaming(dir.Write("text.3ds", "this is not a 3ds file\n"));
  // A binary STL whose header promises 12 triangles but holds one.
  std::string stl(80, ' ');
  const uint32_t promised = 12;
  stl.append(reinterpret_cast<const char*>(&promised), 4);
  stl.append(50, '\0');
  ExpectFailureNaming(dir.Write("truncated.stl", stl));
  // Only points and a line: parses, but nothing to make a body of.
  ExpectFailureNaming(dir.Write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"));
  // One triangle with all corners equal: dropped by the weld.
  ExpectFailureNaming(dir.Write("point.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"));
}

// Non-finite or astronomically large coordinates (found by the mesh fuzzer: a NaN reached the
// welding grid's integer cell index) are refused naming the file and the vertex.
TEST(MeshImport, NonFiniteOrHugeCoordinatesFailNamingTheVertex) {
  const ScratchDir dir;
  ExpectFailureNaming(dir.Write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n"),
                      "vertex 3");
  ExpectFailureNaming(dir.Write("huge.obj", "v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n"),
                      "vertex 2");
  // Debian's assimp reads single-precision floats (1e300 becomes inf): 1e30 is about as large
  // as a file can say, and it is accepted.
  EXPECT_TRUE(
      ImportSurfaceMesh(dir.Write("big.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1e30 0\nf 1 2 3\n")).ok());
}

TEST(MeshImport, WeldsSubMeshesAndDropsDegenerateTriangles) {
  const ScratchDir dir;
  // A tetrahedron split into two OBJ groups that each repeat the shared vertices, plus one
  // triangle with a repeated corner and one whose corners are collinear.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "g a\nf 1 3 2\nf 1 2 4\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0.5 0 0\n"
      "g b\nf 5 8 7\nf 6 7 8\nf 5 6 6\nf 5 9 6\n";
  const StatusOr<ImportedMesh> m = ImportSurfaceMesh(dir.Write("split_tet.obj", obj));
  ASSERT_TRUE(m.ok()) << m.status().message();
  const MeshImportReport& r = m.value().report;
  EXPECT_EQ(r.weld.num_repeated_index_triangles, 1);
  EXPECT_EQ(r.weld.num_zero_area_triangles, 1);
  EXPECT_EQ(r.topology.num_vertices, 4);
  EXPECT_EQ(r.topology.num_triangles, 4);
  EXPECT_TRUE(r.topology.closed) << MeshTopologySummary(r.topology);
  ASSERT_TRUE(r.topology.signed_volume.has_value());
  EXPECT_NEAR(*r.topology.signed_volume, 1.0 / 6.0, 1e-12);
}

TEST(MeshImport, UnitsAreAppliedAfterTheWeld) {
  MeshImportOptions options;
  options.units.mode = MeshScaleOptions::Mode::kTargetHeight;
  options.units.height_axis = 1;
  options.units.target_height_m = 0.25;
  const StatusOr<ImportedMesh> m = ImportSurfaceMesh(kModels + "/OBJ/box.obj", options);
  ASSERT_TRUE(m.ok()) << m.status().message();
  const MeshTopology& t = m.value().report.topology;
  EXPECT_NEAR(t.bbox_max.y() - t.bbox_min.y(), 0.25, 1e-12);
  EXPECT_NEAR(m.value().report.scale, 0.25, 1e-5);
  EXPECT_NEAR(*t.signed_volume, std::pow(0.25, 3), 1e-7);
}

TEST(MeshImport, InvalidOptionsAreRejectedNamingTheField) {
  MeshImportOptions options;
  options.importer_limits.timeout_s = 0;
  const StatusOr<ImportedMesh> m = ImportSurfaceMesh(kModels + "/OBJ/box.obj", options);
  ASSERT_FALSE(m.ok());
  EXPECT_THAT(m.status().message(), HasSubstr("timeout_s"));
}

}  // namespace
}  // namespace deformplan
