#include "core/export/surface_uvs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/base/binary_io.h"
#include "core/export/mesh_file_uvs.h"
#include "core/export/obj_sequence.h"
#include "test/testing/tiny_animation.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;
using testing_util::MakeTinyAnimation;

const char kSpider[] = "/usr/share/assimp/models/OBJ/spider.obj";

// One UV per corner of the tiny tetrahedron: faces 0–2 share a chart, face 3 has its own, so
// vertices 1, 2 and 3 (on face 3 and on the others) each carry two UVs.
Eigen::Matrix2Xd TetrahedronCornerUvs(const SurfaceAnimation& animation) {
  Eigen::Matrix2Xd uvs(2, 3 * animation.triangles.cols());
  for (Eigen::Index f = 0; f < animation.triangles.cols(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = animation.triangles(k, f);
      uvs.col(3 * f + k) = f < 3 ? Eigen::Vector2d(0.1 * v, 0.2 * v)
                                 : Eigen::Vector2d(0.5 + 0.1 * v, 0.9 - 0.1 * v);
    }
  return uvs;
}

// An OBJ file of the tiny animation's rest tetrahedron, under the test temp dir: with the UVs
// of TetrahedronCornerUvs (one "vt" per corner) when `uvs` is given, without any otherwise.
fs::path UvTetrahedronFile(const std::string& name, const SurfaceAnimation& tiny,
                           const Eigen::Matrix2Xd* uvs) {
  const fs::path file =
      fs::path(::testing::TempDir()) / (name + "_" + std::to_string(getpid()) + ".obj");
  std::ofstream obj(file);
  for (Eigen::Index v = 0; v < tiny.rest.cols(); ++v)
    obj << "v " << tiny.rest(0, v) << " " << tiny.rest(1, v) << " " << tiny.rest(2, v) << "\n";
  if (uvs != nullptr)
    for (Eigen::Index c = 0; c < uvs->cols(); ++c)
      obj << "vt " << (*uvs)(0, c) << " " << (*uvs)(1, c) << "\n";
  for (Eigen::Index f = 0; f < tiny.triangles.cols(); ++f) {
    obj << "f";
    for (int k = 0; k < 3; ++k) {
      obj << " " << tiny.triangles(k, f) + 1;
      if (uvs != nullptr) obj << "/" << 3 * f + k + 1;
    }
    obj << "\n";
  }
  return file;
}

TEST(SplitAtUvSeams, OneVertexPerSurfaceVertexAndUvPair) {
  const SurfaceAnimation animation = MakeTinyAnimation(1);
  const Eigen::Matrix2Xd corner_uvs = TetrahedronCornerUvs(animation);
  const UvSeamSplit split = SplitAtUvSeams(animation.triangles, corner_uvs);
  // 4 vertices on the shared chart plus vertices 1, 2, 3 again on face 3's.
  ASSERT_EQ(split.surface_vertex.size(), 7u);
  ASSERT_EQ(split.uvs.cols(), 7);
  for (Eigen::Index f = 0; f < animation.triangles.cols(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = split.triangles(k, f);
      EXPECT_EQ(split.surface_vertex[u], animation.triangles(k, f));
      EXPECT_EQ(split.uvs.col(u), corner_uvs.col(3 * f + k));
    }
  // Without seams nothing splits.
  Eigen::Matrix2Xd seamless(2, corner_uvs.cols());
  for (Eigen::Index c = 0; c < seamless.cols(); ++c)
    seamless.col(c) = Eigen::Vector2d(animation.triangles(c % 3, c / 3), 0);
  EXPECT_EQ(SplitAtUvSeams(animation.triangles, seamless).surface_vertex.size(), 4u);
}

TEST(ImportSurfaceMesh, KeepingUvsWeldsTheSameMeshAndFollowsEveryCorner) {
  if (!fs::exists(kSpider)) GTEST_SKIP() << kSpider << " missing (assimp-testmodels)";
  StatusOr<ImportedMesh> plain = ImportSurfaceMesh(kSpider);
  MeshImportOptions options;
  options.keep_uvs = true;
  StatusOr<ImportedMesh> with_uvs = ImportSurfaceMesh(kSpider, options);
  ASSERT_TRUE(plain.ok()) << plain.status().message();
  ASSERT_TRUE(with_uvs.ok()) << with_uvs.status().message();
  EXPECT_EQ(plain.value().corner_uvs.cols(), 0);
  EXPECT_EQ(with_uvs.value().mesh.vertices, plain.value().mesh.vertices);
  EXPECT_EQ(with_uvs.value().mesh.triangles, plain.value().mesh.triangles);
  const Eigen::Matrix2Xd& uvs = with_uvs.value().corner_uvs;
  ASSERT_EQ(uvs.cols(), 3 * plain.value().mesh.num_triangles());
  // Every corner's UV is one of the file's "vt" lines (assimp reads OBJ UVs as written).
  std::vector<Eigen::Vector2d> file_uvs;
  std::ifstream obj(kSpider);
  for (std::string line; std::getline(obj, line);) {
    if (line.rfind("vt ", 0) != 0) continue;
    std::istringstream fields(line.substr(3));
    Eigen::Vector2d uv;
    fields >> uv.x() >> uv.y();
    file_uvs.push_back(uv);
  }
  ASSERT_FALSE(file_uvs.empty());
  for (Eigen::Index c = 0; c < uvs.cols(); ++c) {
    double nearest = 1e300;
    for (const Eigen::Vector2d& uv : file_uvs) nearest = std::min(nearest, (uv - uvs.col(c)).norm());
    ASSERT_LT(nearest, 1e-6) << "corner " << c << ": " << uvs.col(c).transpose();
  }
  // Seams give some vertices two UVs.
  const UvSeamSplit split = SplitAtUvSeams(with_uvs.value().mesh.triangles, uvs);
  EXPECT_GT(split.surface_vertex.size(), static_cast<size_t>(plain.value().mesh.num_vertices()));
}

TEST(AttachCornerUvs, LinesUpAScaledMovedBodyAndRefusesAnother) {
  // A file of the tetrahedron with two UV charts, read back through assimp.
  const SurfaceAnimation tiny = MakeTinyAnimation(1);
  const Eigen::Matrix2Xd corner_uvs = TetrahedronCornerUvs(tiny);
  const fs::path file = UvTetrahedronFile("uv_tet", tiny, &corner_uvs);
  MeshImportOptions options;
  options.keep_uvs = true;
  StatusOr<ImportedMesh> source = ImportSurfaceMesh(file.string(), options);
  StatusOr<ImportedMesh> plain = ImportSurfaceMesh(file.string());
  fs::remove(file);
  ASSERT_TRUE(source.ok()) << source.status().message();
  ASSERT_TRUE(plain.ok()) << plain.status().message();
  // Each corner keeps the UV written for it (assimp may renumber the vertices).
  const SurfaceMesh& mesh = source.value().mesh;
  ASSERT_EQ(mesh.num_triangles(), tiny.triangles.cols());
  for (Eigen::Index f = 0; f < tiny.triangles.cols(); ++f)
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((mesh.vertices.col(mesh.triangles(k, f)) -
                 tiny.rest.col(tiny.triangles(k, f))).norm(), 1e-6);
      EXPECT_LT((source.value().corner_uvs.col(3 * f + k) - corner_uvs.col(3 * f + k)).norm(),
                1e-6);
    }

  // The body's surface: the plain import (as a body is made) scaled to another size, moved.
  auto body_surface = [&] {
    SurfaceAnimation animation = MakeTinyAnimation(2);
    animation.rest = (2.5 * plain.value().mesh.vertices).colwise() + Eigen::Vector3d(1, -2, 3);
    animation.triangles = plain.value().mesh.triangles;
    return animation;
  };
  SurfaceAnimation animation = body_surface();
  ASSERT_TRUE(AttachCornerUvs(source.value(), &animation).ok());
  EXPECT_EQ(animation.corner_uvs, source.value().corner_uvs);

  SurfaceAnimation bent = body_surface();
  bent.rest(0, 1) += 0.01;
  const Status moved = AttachCornerUvs(source.value(), &bent);
  ASSERT_FALSE(moved.ok());
  EXPECT_NE(moved.message().find("vertices differ"), std::string::npos) << moved.message();
  EXPECT_EQ(bent.corner_uvs.cols(), 0);

  SurfaceAnimation flipped = body_surface();
  std::swap(flipped.triangles(1, 0), flipped.triangles(2, 0));
  EXPECT_FALSE(AttachCornerUvs(source.value(), &flipped).ok());
  ImportedMesh without = source.value();
  without.corner_uvs.resize(2, 0);
  EXPECT_FALSE(AttachCornerUvs(without, &animation).ok());
}

// What an export does with the body's mesh file: its UVs when it is the file the body was made
// from; nothing, and no error, when it has none; an error naming the file when it is missing
// or changed, so that the export says why its UVs are gone.
TEST(AttachMeshFileUvs, AttachesTheUnchangedFilesUvsAndNamesAMissingOrChangedFile) {
  const SurfaceAnimation tiny = MakeTinyAnimation(1);
  const Eigen::Matrix2Xd corner_uvs = TetrahedronCornerUvs(tiny);
  const fs::path file = UvTetrahedronFile("mesh_file_uvs", tiny, &corner_uvs);
  const fs::path plain = UvTetrahedronFile("mesh_file_no_uvs", tiny, nullptr);
  const StatusOr<std::uint64_t> checksum = FileChecksum(file.string());
  ASSERT_TRUE(checksum.ok()) << checksum.status().message();

  // The body's render surface as a body is made: the file's plain import (assimp may renumber).
  const StatusOr<ImportedMesh> imported = ImportSurfaceMesh(file.string());
  ASSERT_TRUE(imported.ok()) << imported.status().message();
  SurfaceAnimation animation = MakeTinyAnimation(2);
  animation.rest = imported.value().mesh.vertices;
  animation.triangles = imported.value().mesh.triangles;
  const StatusOr<bool> attached = AttachMeshFileUvs(file.string(), checksum.value(), &animation);
  ASSERT_TRUE(attached.ok()) << attached.status().message();
  EXPECT_TRUE(attached.value());
  EXPECT_EQ(animation.corner_uvs.cols(), corner_uvs.cols());

  SurfaceAnimation without = MakeTinyAnimation(2);
  const StatusOr<bool> none = AttachMeshFileUvs(plain.string(), 0, &without);
  ASSERT_TRUE(none.ok()) << none.status().message();
  EXPECT_FALSE(none.value());
  EXPECT_EQ(without.corner_uvs.cols(), 0);

  SurfaceAnimation changed = MakeTinyAnimation(2);
  const StatusOr<bool> other = AttachMeshFileUvs(file.string(), checksum.value() + 1, &changed);
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.status().message().find("'" + file.string() + "' changed since the body was made"),
            std::string::npos)
      << other.status().message();
  EXPECT_EQ(changed.corner_uvs.cols(), 0);

  fs::remove(file);
  fs::remove(plain);
  SurfaceAnimation gone = MakeTinyAnimation(2);
  const StatusOr<bool> missing = AttachMeshFileUvs(file.string(), checksum.value(), &gone);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("'" + file.string() + "' cannot be read"),
            std::string::npos)
      << missing.status().message();
  EXPECT_EQ(gone.corner_uvs.cols(), 0);
}

TEST(AnimationToObjSequence, WritesTheUvsOfEveryCorner) {
  SurfaceAnimation animation = MakeTinyAnimation(2);
  animation.corner_uvs = TetrahedronCornerUvs(animation);
  const ExportFiles files = AnimationToObjSequence(animation, SceneGeometry(), 0.1);
  ASSERT_FALSE(files.empty());
  const std::string& obj = files[0].second;
  int vt = 0;
  std::set<std::string> faces;
  std::istringstream lines(obj);
  for (std::string line; std::getline(lines, line);) {
    vt += line.rfind("vt ", 0) == 0;
    if (line.rfind("f ", 0) == 0) faces.insert(line);
  }
  EXPECT_EQ(vt, 7);
  // Face 3 = (1, 2, 3) on its own chart: split vertices 5, 6, 7 (1-based) for its UVs.
  EXPECT_EQ(faces.count("f 2/5/2 3/6/3 4/7/4"), 1u) << obj;
}

}  // namespace
}  // namespace deformplan
