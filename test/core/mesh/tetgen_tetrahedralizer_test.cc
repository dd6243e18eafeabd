#include "core/mesh/tetgen_tetrahedralizer.h"

#include <gtest/gtest.h>

#include "core/mesh/tet_mesh_stats.h"
#include "test/testing/procedural_surfaces.h"

namespace deformplan {
namespace {

using testing_util::Concatenate;
using testing_util::MakeBoxSurface;
using testing_util::MakeOpenBoxSurface;
using testing_util::MakeUvSphere;
using testing_util::SurfaceVolume;

bool Contains(const Status& status, const std::string& text) {
  return status.message().find(text) != std::string::npos;
}

TEST(CheckClosedManifold, AcceptsClosedSurfacesAndNamesTheFault) {
  EXPECT_TRUE(CheckClosedManifold(MakeBoxSurface({0, 0, 0}, {1, 1, 1})).ok());
  EXPECT_TRUE(CheckClosedManifold(MakeUvSphere({0, 0, 0}, 1, 6, 8)).ok());
  EXPECT_TRUE(Contains(CheckClosedManifold(MakeOpenBoxSurface({0, 0, 0}, {1, 1, 1})), "open"));
  SurfaceMesh flipped = MakeBoxSurface({0, 0, 0}, {1, 1, 1});
  flipped.triangles.col(0).reverseInPlace();
  EXPECT_TRUE(Contains(CheckClosedManifold(flipped), "oriented"));
  // Every face twice: four faces on each edge.
  SurfaceMesh doubled = MakeBoxSurface({0, 0, 0}, {1, 1, 1});
  doubled.triangles = Eigen::Matrix3Xi(doubled.triangles.replicate(1, 2));
  EXPECT_TRUE(Contains(CheckClosedManifold(doubled), "not manifold"));
  SurfaceMesh degenerate = MakeBoxSurface({0, 0, 0}, {1, 1, 1});
  degenerate.triangles(2, 5) = degenerate.triangles(1, 5);
  EXPECT_TRUE(Contains(CheckClosedManifold(degenerate), "triangle 5 repeats"));
}

TEST(TetGenOptions, RejectsOutOfRangeSwitches) {
  std::string why;
  TetGenOptions options;
  EXPECT_TRUE(options.IsValid(&why));
  options.max_radius_edge_ratio = 0.5;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("max_radius_edge_ratio = 0.5"), std::string::npos) << why;
  options = {};
  options.max_volume = -1;
  EXPECT_FALSE(options.IsValid(&why));
}

// TetGenTetrahedralize exists only in builds with TetGen (kTetGenAvailable).
#ifdef DEFORMPLAN_WITH_TETGEN
TEST(TetGenTetrahedralizer, BoxVolumeIsExact) {
  const Eigen::Vector3d lo(0.1, -0.3, 0.7), size(1.0, 0.6, 0.4);
  TetGenOptions options;
  options.max_volume = 1e-3;
  const StatusOr<TetMesh> mesh = TetGenTetrahedralize(MakeBoxSurface(lo, lo + size), options);
  ASSERT_TRUE(mesh.ok()) << mesh.status().message();
  const TetMeshStats stats = ComputeTetMeshStats(mesh.value());
  EXPECT_NEAR(stats.total_volume, size.prod(), 1e-12);
  EXPECT_GT(stats.min_volume, 0);
  EXPECT_LE(stats.max_volume, options.max_volume * (1 + 1e-12));
  EXPECT_GT(mesh.value().num_tets(), size.prod() / options.max_volume);
  EXPECT_EQ(stats.num_components, 1);
  LOG(INFO) << "TetGen box: " << mesh.value().num_tets() << " tets, quality " << stats.min_quality
            << " .. " << stats.max_quality;
}

// The boundary is the input polyhedron, so the volume is the polyhedral one, not 4/3 π R³.
TEST(TetGenTetrahedralizer, SphereVolumeIsThePolyhedralVolume) {
  const SurfaceMesh sphere = MakeUvSphere({0.2, 0, -0.1}, 1.0, 16, 32);
  const StatusOr<TetMesh> mesh = TetGenTetrahedralize(sphere, {});
  ASSERT_TRUE(mesh.ok()) << mesh.status().message();
  const TetMeshStats stats = ComputeTetMeshStats(mesh.value());
  EXPECT_NEAR(stats.total_volume, SurfaceVolume(sphere), 1e-12);
  EXPECT_LT(stats.total_volume, 4.0 / 3.0 * M_PI);
  EXPECT_GT(stats.min_volume, 0);
  EXPECT_EQ(stats.num_components, 1);
  // Input vertices stay vertices of the mesh (first, in input order).
  EXPECT_EQ(mesh.value().rest.leftCols(sphere.num_vertices()), sphere.vertices);
}

TEST(TetGenTetrahedralizer, RejectsSelfIntersectingSurfaceWithAMessage) {
  const SurfaceMesh both =
      Concatenate(MakeUvSphere({0, 0, 0}, 1.0, 8, 16), MakeUvSphere({1, 0, 0}, 1.0, 8, 16));
  const StatusOr<TetMesh> mesh = TetGenTetrahedralize(both, {});
  ASSERT_FALSE(mesh.ok());
  EXPECT_TRUE(Contains(mesh.status(), "self-intersections")) << mesh.status().message();
}

TEST(TetGenTetrahedralizer, RejectsOpenSurfaceWithAMessage) {
  const StatusOr<TetMesh> mesh = TetGenTetrahedralize(MakeOpenBoxSurface({0, 0, 0}, {1, 1, 1}), {});
  ASSERT_FALSE(mesh.ok());
  EXPECT_TRUE(Contains(mesh.status(), "open")) << mesh.status().message();
}
#endif  // DEFORMPLAN_WITH_TETGEN

}  // namespace
}  // namespace deformplan
