#include "core/mesh/surface_embedding.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/mesh/box_tet_mesh.h"
#include "test/testing/procedural_surfaces.h"

namespace deformplan {
namespace {

// Surface vertices as columns, no triangles needed beyond one valid one.
SurfaceMesh Points(const Eigen::Matrix3Xd& points) {
  SurfaceMesh s;
  s.vertices = points;
  s.triangles = Eigen::Matrix3Xi::Zero(3, 1);
  return s;
}

Eigen::Vector3d Embedded(const TetMesh& mesh, const SurfaceEmbedding& e, int v) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) x += e.barycentric(k, v) * mesh.rest.col(mesh.tets(k, e.tet[v]));
  return x;
}

TEST(SurfaceEmbedding, InsideVerticesAreReproducedWithValidWeights) {
  const TetMesh mesh = MakeBoxTetMesh({4, 3, 2}, {2, 1.5, 1}, {-1, 0, 0});
  const SurfaceMesh surface = testing_util::MakeUvSphere({0, 0.75, 0.5}, 0.45, 8, 16);
  SurfaceEmbeddingReport report;
  const StatusOr<SurfaceEmbedding> e = EmbedSurface(mesh, surface, {}, &report);
  ASSERT_TRUE(e.ok()) << e.status().message();
  EXPECT_EQ(report.num_outside, 0);
  EXPECT_EQ(report.max_distance, 0.0);
  for (int v = 0; v < surface.num_vertices(); ++v) {
    EXPECT_GE(e.value().barycentric.col(v).minCoeff(), -1e-9) << v;
    EXPECT_NEAR(e.value().barycentric.col(v).sum(), 1.0, 1e-12) << v;
    EXPECT_LT((Embedded(mesh, e.value(), v) - surface.vertices.col(v)).norm(), 1e-12) << v;
  }
}

// Points on shared faces, edges and corners are inside several tets; any of them will do.
TEST(SurfaceEmbedding, GridCornersAndFacesAreInside) {
  const TetMesh mesh = MakeBoxTetMesh({2, 2, 2}, {1, 1, 1});
  Eigen::Matrix3Xd points(3, 3);
  points << 0.5, 0, 0.25,  //
      0.5, 0, 0.5,         //
      0.5, 0, 0.5;
  SurfaceEmbeddingReport report;
  const StatusOr<SurfaceEmbedding> e = EmbedSurface(mesh, Points(points), {}, &report);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(report.num_outside, 0);
  for (int v = 0; v < 3; ++v)
    EXPECT_LT((Embedded(mesh, e.value(), v) - points.col(v)).norm(), 1e-12);
}

// Outside a unit box, a point 0.3 above the middle of the top face binds to the face point
// below it, and a point at (−0.2, −0.2, −0.2) to the corner at distance 0.2 √3.
TEST(SurfaceEmbedding, OutsideVertexBindsToTheClosestPointAndReportsTheDistance) {
  const TetMesh mesh = MakeBoxTetMesh({3, 3, 3}, {1, 1, 1});
  Eigen::Matrix3Xd points(3, 3);
  points << 0.5, -0.2, 0.2,  //
      0.5, -0.2, 0.2,        //
      1.3, -0.2, 0.2;
  SurfaceEmbeddingReport report;
  const StatusOr<SurfaceEmbedding> e = EmbedSurface(mesh, Points(points), {}, &report);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(report.num_outside, 2);
  EXPECT_NEAR(report.max_distance, 0.2 * std::sqrt(3.0), 1e-12);
  const Eigen::Vector3d closest[2] = {{0.5, 0.5, 1.0}, {0, 0, 0}};
  for (int v = 0; v < 2; ++v) {
    EXPECT_GE(e.value().barycentric.col(v).minCoeff(), 0.0);
    EXPECT_NEAR(e.value().barycentric.col(v).sum(), 1.0, 1e-12);
    EXPECT_LT((Embedded(mesh, e.value(), v) - closest[v]).norm(), 1e-12) << v;
  }
}

TEST(SurfaceEmbedding, RejectsEmptyMeshAndBadTolerance) {
  const SurfaceMesh surface = Points(Eigen::Matrix3Xd::Zero(3, 1));
  EXPECT_FALSE(EmbedSurface(TetMesh(), surface).ok());
  SurfaceEmbeddingOptions options;
  options.tolerance = -1;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("tolerance"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
