// The tetrahedralizers on real assets from assimp-testmodels (imported with core/mesh_import).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/mesh/mesh_import.h"
#include "core/mesh/tet_mesh_stats.h"
#include "core/mesh/tetrahedralize.h"
#include "test/testing/procedural_surfaces.h"
#include "test/testing/usable_body.h"

namespace deformplan {
namespace {

using testing_util::ExpectUsableBody;
using testing_util::SurfaceVolume;

SurfaceMesh Import(const std::string& model) {
  StatusOr<ImportedMesh> imported =
      ImportSurfaceMesh(std::string(DEFORMPLAN_ASSIMP_MODELS) + "/" + model);
  EXPECT_TRUE(imported.ok()) << imported.status().message();
  return std::move(imported).value().mesh;
}

// Spider and Wuson are open and made of many parts (18 and 51): only the voxel path takes
// them, and the result must still be one body holding every render vertex.
void ExpectVoxelBodyHoldsEverything(const std::string& model) {
  const SurfaceMesh surface = Import(model);
  TetrahedralizeOptions options;
  options.voxel.resolution = 32;
  const StatusOr<TetrahedralizeResult> result = Tetrahedralize(surface, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectUsableBody(result.value(), surface, options);
  EXPECT_EQ(result.value().embedding_report.num_outside, 0);
  const TetMeshStats stats = ComputeTetMeshStats(result.value().mesh);
  const VoxelTetrahedralizerReport& voxel = result.value().voxel;
  LOG(INFO) << model << ": " << surface.num_vertices() << " render vertices, "
            << result.value().mesh.num_tets() << " tets, " << voxel.num_components
            << " pieces joined by " << voxel.num_bridge_cells << " bridge cells, quality "
            << stats.min_quality << " .. " << stats.max_quality;
}

TEST(TetrahedralizeAssets, VoxelSpiderIsOneBodyHoldingEveryVertex) {
  ExpectVoxelBodyHoldsEverything("OBJ/spider.obj");
}

TEST(TetrahedralizeAssets, VoxelWusonIsOneBodyHoldingEveryVertex) {
  ExpectVoxelBodyHoldsEverything("OBJ/WusonOBJ.obj");
}

TEST(TetrahedralizeAssets, TetGenRejectsTheOpenSpiderAndTheSelfIntersectingDuck) {
  if (!kTetGenAvailable) GTEST_SKIP() << "built without TetGen";
  TetrahedralizeOptions options;
  options.method = TetMethod::kTetGen;
  const StatusOr<TetrahedralizeResult> spider = Tetrahedralize(Import("OBJ/spider.obj"), options);
  ASSERT_FALSE(spider.ok());
  EXPECT_NE(spider.status().message().find("closed manifold"), std::string::npos)
      << spider.status().message();
  const StatusOr<TetrahedralizeResult> duck = Tetrahedralize(Import("Collada/duck.dae"), options);
  ASSERT_FALSE(duck.ok());
  EXPECT_NE(duck.status().message().find("self-intersections"), std::string::npos)
      << duck.status().message();
}

// The rock is closed and free of self-intersections. Unlike the procedural box and sphere
// (exact to 1e-12), its tet volume deviates from the polyhedral one by a relative 1.1e-7 with
// quality refinement and 1.0e-8 without; not explained yet (possibly TetGen's coplanarity
// tolerance -T = 1e-8 moving Steiner points off nearly flat facets), hence the 1e-6 bound.
TEST(TetrahedralizeAssets, TetGenFelsKeepsThePolyhedralVolume) {
  if (!kTetGenAvailable) GTEST_SKIP() << "built without TetGen";
  const SurfaceMesh fels = Import("3DS/fels.3ds");
  TetrahedralizeOptions options;
  options.method = TetMethod::kTetGen;
  const StatusOr<TetrahedralizeResult> result = Tetrahedralize(fels, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  ExpectUsableBody(result.value(), fels, options);
  const double volume = std::abs(SurfaceVolume(fels));  // The file may wind inward.
  EXPECT_NEAR(ComputeTetMeshStats(result.value().mesh).total_volume, volume, 1e-6 * volume);
}

}  // namespace
}  // namespace deformplan
