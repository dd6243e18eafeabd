#include "core/mesh/tet_mesh_stats.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

// Alternate cube corners: a regular tet of edge a = 2√2 and volume a³ / (6√2) = 8/3.
TEST(TetMeshStats, RegularTetHasQualityOne) {
  TetMesh mesh;
  mesh.rest.resize(3, 4);
  mesh.rest << 1, 1, -1, -1,  //
      1, -1, 1, -1,           //
      1, -1, -1, 1;
  mesh.tets.resize(4, 1);
  mesh.tets << 0, 2, 1, 3;
  const TetMeshStats stats = ComputeTetMeshStats(mesh);
  EXPECT_NEAR(stats.min_quality, 1.0, 1e-12);
  EXPECT_NEAR(stats.total_volume, 8.0 / 3.0, 1e-12);
  EXPECT_EQ(stats.num_components, 1);
}

TEST(TetMeshStats, CountsFaceConnectedPieces) {
  const TetMesh a = MakeBoxTetMesh({2, 1, 1}, {1, 1, 1});
  EXPECT_EQ(ComputeTetMeshStats(a).num_components, 1);
  EXPECT_NEAR(ComputeTetMeshStats(a).total_volume, 1.0, 1e-12);
  // The same mesh twice with disjoint vertex numbers: two pieces.
  TetMesh two;
  two.rest.resize(3, 2 * a.num_vertices());
  two.rest << a.rest, (a.rest.array() + 5.0).matrix();
  two.tets.resize(4, 2 * a.num_tets());
  two.tets << a.tets, (a.tets.array() + a.num_vertices()).matrix();
  EXPECT_EQ(ComputeTetMeshStats(two).num_components, 2);
  // Flipping one tet shows up as a negative minimum volume.
  std::swap(two.tets(1, 0), two.tets(2, 0));
  EXPECT_LT(ComputeTetMeshStats(two).min_volume, 0);
}

}  // namespace
}  // namespace deformplan
