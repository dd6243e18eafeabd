// The acceptance check shared by the tetrahedralization tests.
#ifndef DEFORMPLAN_TEST_CORE_USABLE_BODY_H_
#define DEFORMPLAN_TEST_CORE_USABLE_BODY_H_

#include <gtest/gtest.h>

#include "core/mesh/surface_mesh.h"
#include "core/mesh/tet_mesh_stats.h"
#include "core/mesh/tetrahedralize.h"

namespace deformplan {
namespace testing_util {

// The checks every tetrahedralization must pass: one face-connected piece, no inverted or
// flat tet, and every render vertex bound by four weights ≥ −tolerance summing to 1.
inline void ExpectUsableBody(const TetrahedralizeResult& result, const SurfaceMesh& surface,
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

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_CORE_USABLE_BODY_H_
