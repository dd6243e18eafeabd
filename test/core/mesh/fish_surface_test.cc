#include "core/mesh/fish_surface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/base/atomic_file.h"
#include "core/mesh/mesh_import.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/surface_obj.h"
#include "core/mesh/tetgen_tetrahedralizer.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

FishSurfaceOptions SmallFish() {
  FishSurfaceOptions options;
  options.rings = 16;
  options.segments = 12;
  return options;
}

TEST(FishSurface, IsClosedConsistentlyOrientedGenusZeroWithPositiveVolume) {
  const FishSurfaceOptions options = SmallFish();
  const StatusOr<SurfaceMesh> fish = MakeFishSurface(options);
  ASSERT_TRUE(fish.ok()) << fish.status().message();
  const int ring_vertices = options.rings * options.segments;
  EXPECT_EQ(fish.value().num_vertices(), ring_vertices + 2);
  EXPECT_EQ(fish.value().num_triangles(), 2 * ring_vertices);
  const MeshTopology t = ComputeMeshTopology(fish.value());
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.num_boundary_edges, 0);
  EXPECT_EQ(t.num_nonmanifold_edges, 0);
  EXPECT_EQ(t.num_misoriented_edges, 0);
  EXPECT_EQ(t.num_components, 1);
  EXPECT_EQ(t.num_vertices - t.num_edges + t.num_triangles, 2);  // Euler: a sphere.
  ASSERT_TRUE(t.signed_volume.has_value());
  EXPECT_GT(*t.signed_volume, 0.0);  // Outward winding.
  // The volume is below that of the bounding box of the body alone.
  EXPECT_LT(*t.signed_volume, options.length * options.body_height * options.body_width);
}

TEST(FishSurface, SpansItsLengthAndFinAndStaysWithinItsBodyWidth) {
  const FishSurfaceOptions options = SmallFish();
  const MeshTopology t = ComputeMeshTopology(MakeFishSurface(options).value());
  EXPECT_DOUBLE_EQ(t.bbox_min.x(), 0.0);
  EXPECT_DOUBLE_EQ(t.bbox_max.x(), options.length);
  // The fin's trailing edge is the tallest cross-section (fin_height > body_height).
  EXPECT_NEAR(t.bbox_max.z(), 0.5 * options.fin_height, 1e-12);
  EXPECT_NEAR(t.bbox_min.z(), -0.5 * options.fin_height, 1e-12);
  EXPECT_LE(t.bbox_max.y(), 0.5 * options.body_width);
  EXPECT_GT(t.bbox_max.y(), 0.4 * options.body_width);
}

TEST(FishSurface, TetGenMeshesItToTheSurfaceVolume) {
  if (!kTetGenAvailable) GTEST_SKIP() << "built without TetGen";
  const SurfaceMesh fish = MakeFishSurface(SmallFish()).value();
  ASSERT_TRUE(CheckClosedManifold(fish).ok());
  TetGenOptions options;
  options.max_radius_edge_ratio = 0;  // Boundary recovery only: fast, and volume is exact.
  const StatusOr<TetMesh> tets = TetGenTetrahedralize(fish, options);
  ASSERT_TRUE(tets.ok()) << tets.status().message();  // Fails on self-intersections.
  double volume = 0;
  for (int e = 0; e < tets.value().num_tets(); ++e) {
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k)
      edges.col(k) = tets.value().rest.col(tets.value().tets(k + 1, e)) -
                     tets.value().rest.col(tets.value().tets(0, e));
    volume += edges.determinant() / 6.0;
  }
  // Not to round-off: TetGen snaps near-coincident points within its relative tolerance
  // (switch T, 1e-8 of the bounding box) while recovering the boundary.
  const double surface_volume = *ComputeMeshTopology(fish).signed_volume;
  EXPECT_NEAR(volume, surface_volume, 1e-6 * surface_volume);
}

TEST(FishSurface, ObjTextReadsBackThroughAssimp) {
  const SurfaceMesh fish = MakeFishSurface(SmallFish()).value();
  const std::string path =
      (std::filesystem::temp_directory_path() / "deformplan_fish_surface_test.obj").string();
  ASSERT_TRUE(WriteFilesAtomically({{path, SurfaceMeshToObj(fish, "a test fish\nline two")}}).ok());
  const StatusOr<ImportedMesh> imported = ImportSurfaceMesh(path);
  std::remove(path.c_str());
  ASSERT_TRUE(imported.ok()) << imported.status().message();
  const MeshTopology in = ComputeMeshTopology(imported.value().mesh);
  const MeshTopology out = ComputeMeshTopology(fish);
  EXPECT_EQ(in.num_vertices, out.num_vertices);
  EXPECT_EQ(in.num_triangles, out.num_triangles);
  EXPECT_EQ(in.num_misoriented_edges, 0);
  ASSERT_TRUE(in.signed_volume.has_value());
  EXPECT_NEAR(*in.signed_volume, *out.signed_volume, 1e-6 * *out.signed_volume);
}

TEST(FishSurface, RejectsInvalidOptionsNamingTheField) {
  struct Case {
    void (*set)(FishSurfaceOptions*);
    const char* field;
  };
  const Case cases[] = {
      {[](FishSurfaceOptions* o) { o->length = 0; }, "length"},
      {[](FishSurfaceOptions* o) { o->fin_thickness = -1; }, "fin_thickness"},
      {[](FishSurfaceOptions* o) { o->tail_start = 1; }, "tail_start"},
      {[](FishSurfaceOptions* o) { o->peduncle_ratio = 0; }, "peduncle_ratio"},
      {[](FishSurfaceOptions* o) { o->rings = 1; }, "rings"},
      {[](FishSurfaceOptions* o) { o->segments = 2; }, "segments"},
      // 65536 x 65536 overflowed the int vertex count.
      {[](FishSurfaceOptions* o) { o->rings = 65536; }, "rings must be <= 4096, got 65536"},
      {[](FishSurfaceOptions* o) { o->segments = 65536; }, "segments must be <= 4096"},
  };
  for (const Case& c : cases) {
    FishSurfaceOptions options;
    c.set(&options);
    const StatusOr<SurfaceMesh> fish = MakeFishSurface(options);
    ASSERT_FALSE(fish.ok()) << c.field;
    EXPECT_THAT(fish.status().message(), HasSubstr(std::string("FishSurfaceOptions.") + c.field));
  }
}

}  // namespace
}  // namespace deformplan
