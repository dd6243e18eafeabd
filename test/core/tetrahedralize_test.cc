#include "core/tetrahedralize.h"

#include <gtest/gtest.h>

#include "core/tet_mesh_stats.h"
#include "test/core/procedural_surfaces.h"

namespace deformplan {
namespace {

using testing::Concatenate;
using testing::MakeBoxSurface;
using testing::MakeOpenBoxSurface;
using testing::MakeUvSphere;

// The checks every tetrahedralization must pass: one face-connected piece, no inverted or
// flat tet, and every render vertex bound by four weights ≥ −tolerance summing to 1.
void ExpectUsableBody(const TetrahedralizeResult& result, const SurfaceMesh& surface,
                      const TetrahedralizeOptions& options) {
  const TetMeshStats stats = ComputeTetMeshStats(result.mesh);
  EXPECT_EQ(stats.num_components, 1);
  EXPECT_GT(stats.min_volume, 0);
  const SurfaceEmbedding& e = result.embedding;
  ASSERT_EQ(e.tet.size(), surface.num_vertices());
  ASSERT_EQ(e.barycentric.cols(), surface.num_vertices());
  EXPECT_EQ(e.surface.vertices, surface.vertices);
  for (int v = 0; v < surface.num_vertices(); ++v) {
    ASSERT_TRUE(e.tet[v] >= 0 && e.tet[v] < result.mesh.num_tets()) << v;
    EXPECT_GE(e.barycentric.col(v).minCoeff(), -options.embedding.tolerance) << v;
    EXPECT_NEAR(e.barycentric.col(v).sum(), 1.0, 1e-12) << v;
  }
}

TEST(Tetrahedralize, MethodNamesRoundTrip) {
  for (TetMethod method : {TetMethod::kVoxel, TetMethod::kTetGen}) {
    const StatusOr<TetMethod> parsed = ParseTetMethod(TetMethodName(method));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed.value(), method);
  }
  const StatusOr<TetMethod> bad = ParseTetMethod("delaunay");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("\"delaunay\""), std::string::npos);
}

TEST(Tetrahedralize, DefaultIsVoxelAndOptionErrorsAreForwarded) {
  TetrahedralizeOptions options;
  EXPECT_EQ(options.method, TetMethod::kVoxel);
  options.voxel.resolution = -2;
  const StatusOr<TetrahedralizeResult> result =
      Tetrahedralize(MakeBoxSurface({0, 0, 0}, {1, 1, 1}), options);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("resolution = -2"), std::string::npos);
}

// Every procedural case the voxel path promises to handle, each embedded with zero distance:
// the kept cells contain the whole surface.
TEST(Tetrahedralize, VoxelPathHandlesOpenMultiPartAndSelfIntersectingSurfaces) {
  const SurfaceMesh sphere = MakeUvSphere({0, 0, 0}, 1.0, 12, 24);
  const std::vector<std::pair<std::string, SurfaceMesh>> cases = {
      {"box", MakeBoxSurface({0, 0, 0}, {1, 0.7, 0.4})},
      {"sphere", sphere},
      {"open box", MakeOpenBoxSurface({0, 0, 0}, {1, 1, 1})},
      {"overlapping spheres", Concatenate(sphere, MakeUvSphere({1, 0, 0}, 1.0, 12, 24))},
      {"two parts", Concatenate(sphere, MakeBoxSurface({2, -0.5, -0.5}, {3, 0.5, 0.5}))},
  };
  TetrahedralizeOptions options;
  options.voxel.resolution = 16;
  for (const auto& [name, surface] : cases) {
    SCOPED_TRACE(name);
    const StatusOr<TetrahedralizeResult> result = Tetrahedralize(surface, options);
    ASSERT_TRUE(result.ok()) << result.status().message();
    ExpectUsableBody(result.value(), surface, options);
    EXPECT_EQ(result.value().embedding_report.num_outside, 0);
  }
}

TEST(Tetrahedralize, TetGenPathMeshesClosedSurfacesAndRejectsSelfIntersections) {
  TetrahedralizeOptions options;
  options.method = TetMethod::kTetGen;
  std::string why;
  if (!kTetGenAvailable) {
    EXPECT_FALSE(options.IsValid(&why));
    EXPECT_NE(why.find("DEFORMPLAN_WITH_TETGEN"), std::string::npos);
    return;
  }
  const SurfaceMesh sphere = MakeUvSphere({0, 0, 0}, 1.0, 12, 24);
  const StatusOr<TetrahedralizeResult> result = Tetrahedralize(sphere, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectUsableBody(result.value(), sphere, options);
  EXPECT_EQ(result.value().embedding_report.num_outside, 0);

  const StatusOr<TetrahedralizeResult> rejected =
      Tetrahedralize(Concatenate(sphere, MakeUvSphere({1, 0, 0}, 1.0, 12, 24)), options);
  ASSERT_FALSE(rejected.ok());
  EXPECT_NE(rejected.status().message().find("use the voxel method"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
