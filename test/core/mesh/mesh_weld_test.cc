#include "core/mesh/mesh_weld.h"

#include <gtest/gtest.h>

#include "core/mesh/mesh_topology.h"

namespace deformplan {
namespace {

// The unit cube as a triangle soup: 12 triangles, each with its own three vertices (36), as a
// format without shared vertices (STL) delivers it. Corner c is at (c & 1, c >> 1 & 1, c >> 2).
SurfaceMesh CubeSoup(double jitter = 0) {
  const int faces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                            {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  SurfaceMesh m;
  m.vertices.resize(3, 36);
  m.triangles.resize(3, 12);
  for (int f = 0; f < 12; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int c = faces[f][k], v = 3 * f + k;
      // Alternate the sign so copies of one corner differ by 2 × jitter.
      const double offset = (v % 2 ? 1 : -1) * jitter;
      m.vertices.col(v) = Eigen::Vector3d(c & 1, (c >> 1) & 1, c >> 2).array() + offset;
      m.triangles(k, f) = v;
    }
  }
  return m;
}

TEST(MeshWeld, CubeSoupWeldsToAClosedCube) {
  SurfaceMesh m = CubeSoup();
  const WeldReport r = WeldVertices(WeldOptions(), &m);
  EXPECT_EQ(r.num_merged_vertices, 28);
  EXPECT_EQ(r.num_dropped_triangles(), 0);
  EXPECT_EQ(m.num_vertices(), 8);
  const MeshTopology t = ComputeMeshTopology(m);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.num_misoriented_edges, 0);
  EXPECT_NEAR(*t.signed_volume, 1.0, 1e-14);
  EXPECT_NEAR(r.absolute_tolerance, 1e-6 * std::sqrt(3.0), 1e-18);
}

TEST(MeshWeld, ToleranceIsRelativeToTheDiagonal) {
  // Copies 2e-7 apart merge at the default 1e-6 × diagonal (1.7e-6) but not at 1e-8.
  SurfaceMesh within = CubeSoup(1e-7);
  EXPECT_EQ(WeldVertices(WeldOptions(), &within).num_merged_vertices, 28);
  SurfaceMesh beyond = CubeSoup(1e-7);
  WeldOptions tight;
  tight.relative_tolerance = 1e-8;
  WeldVertices(tight, &beyond);
  EXPECT_GT(beyond.num_vertices(), 8);
  // Scaling the body scales the tolerance: the same relative jitter still merges.
  SurfaceMesh big = CubeSoup(1e-7);
  big.vertices *= 1e4;
  EXPECT_EQ(WeldVertices(WeldOptions(), &big).num_merged_vertices, 28);
}

TEST(MeshWeld, DegenerateTrianglesAndUnusedVerticesAreDropped) {
  SurfaceMesh m;
  m.vertices.resize(3, 6);
  m.vertices << 0, 1, 0, 0.5, 0, 9,  //
      0, 0, 1, 0, 0, 9,              //
      0, 0, 0, 0, 0, 9;
  m.triangles.resize(3, 4);
  m.triangles << 0, 0, 0, 0,  //
      1, 1, 3, 1,             //
      2, 4, 1, 2;
  // Triangle 1 repeats vertex 0 through the weld (4 == 0); triangle 2 is collinear; the last
  // one repeats triangle 0 and stays (duplicates are a topology matter, not a weld matter).
  const WeldReport r = WeldVertices(WeldOptions(), &m);
  EXPECT_EQ(r.num_merged_vertices, 1);
  EXPECT_EQ(r.num_repeated_index_triangles, 1);
  EXPECT_EQ(r.num_zero_area_triangles, 1);
  EXPECT_EQ(r.num_unreferenced_vertices, 2);  // (0.5, 0, 0) and (9, 9, 9).
  ASSERT_EQ(m.num_vertices(), 3);
  ASSERT_EQ(m.num_triangles(), 2);
  EXPECT_EQ(m.triangles.col(0), Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m.vertices.col(2), Eigen::Vector3d(0, 1, 0));
}

TEST(MeshWeld, CleanMeshComesBackUnchanged) {
  SurfaceMesh m = CubeSoup();
  WeldVertices(WeldOptions(), &m);
  const SurfaceMesh before = m;
  const WeldReport r = WeldVertices(WeldOptions(), &m);
  EXPECT_EQ(r.num_merged_vertices, 0);
  EXPECT_EQ(m.vertices, before.vertices);
  EXPECT_EQ(m.triangles, before.triangles);
}

TEST(MeshWeld, InvalidTolerancesAreRejected) {
  std::string why;
  for (double bad : {0.0, -1e-6, 1e-12, 0.5, std::nan("")}) {
    WeldOptions o;
    o.relative_tolerance = bad;
    EXPECT_FALSE(o.IsValid(&why)) << bad;
    EXPECT_NE(why.find("relative_tolerance"), std::string::npos);
  }
  EXPECT_TRUE(WeldOptions().IsValid(&why));
}

}  // namespace
}  // namespace deformplan
