#include "core/mesh/mesh_topology.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

using ::testing::HasSubstr;

// The regular octahedron with corners at distance r on the axes around `centre`, outward
// winding. Closed form: volume 4/3 r^3, 6 vertices, 12 edges, 8 faces.
SurfaceMesh Octahedron(double r, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  SurfaceMesh m;
  m.vertices.resize(3, 6);
  m.vertices << r, -r, 0, 0, 0, 0,  //
      0, 0, r, -r, 0, 0,            //
      0, 0, 0, 0, r, -r;
  m.vertices.colwise() += centre;
  m.triangles.resize(3, 8);
  // +x = 0, -x = 1, +y = 2, -y = 3, +z = 4, -z = 5; each face is (x, y, z) in CCW order.
  m.triangles << 0, 2, 1, 3, 2, 0, 3, 1,  //
      2, 1, 3, 0, 0, 3, 1, 2,             //
      4, 4, 4, 4, 5, 5, 5, 5;
  return m;
}

TEST(MeshTopology, OctahedronIsClosedWithItsClosedFormVolume) {
  const double r = 0.3;
  // Far from the origin, to check the volume sum is not spoilt by cancellation.
  const MeshTopology t = ComputeMeshTopology(Octahedron(r, {1e3, -2e3, 5e2}));
  EXPECT_EQ(t.num_vertices, 6);
  EXPECT_EQ(t.num_triangles, 8);
  EXPECT_EQ(t.num_edges, 12);
  EXPECT_EQ(t.num_boundary_edges, 0);
  EXPECT_EQ(t.num_nonmanifold_edges, 0);
  EXPECT_EQ(t.num_misoriented_edges, 0);
  EXPECT_EQ(t.num_components, 1);
  EXPECT_TRUE(t.closed);
  ASSERT_TRUE(t.signed_volume.has_value());
  EXPECT_NEAR(*t.signed_volume, 4.0 / 3.0 * r * r * r, 1e-12);
  EXPECT_NEAR(t.bbox_diagonal(), 2 * r * std::sqrt(3.0), 1e-12);
  EXPECT_EQ(t.bbox_min, Eigen::Vector3d(1e3 - r, -2e3 - r, 5e2 - r));
}

TEST(MeshTopology, InwardWindingGivesNegativeVolume) {
  SurfaceMesh m = Octahedron(1.0);
  m.triangles.row(0).swap(m.triangles.row(1));
  const MeshTopology t = ComputeMeshTopology(m);
  EXPECT_NEAR(*t.signed_volume, -4.0 / 3.0, 1e-12);
  EXPECT_EQ(t.num_misoriented_edges, 0);
}

TEST(MeshTopology, OneFlippedFaceShowsAsMisorientedEdges) {
  SurfaceMesh m = Octahedron(1.0);
  std::swap(m.triangles(0, 0), m.triangles(1, 0));
  const MeshTopology t = ComputeMeshTopology(m);
  EXPECT_EQ(t.num_misoriented_edges, 3);
  EXPECT_TRUE(t.closed);
}

TEST(MeshTopology, RemovingAFaceOpensTheSurface) {
  SurfaceMesh m = Octahedron(1.0);
  m.triangles.conservativeResize(3, 7);
  const MeshTopology t = ComputeMeshTopology(m);
  EXPECT_EQ(t.num_boundary_edges, 3);
  EXPECT_FALSE(t.closed);
  EXPECT_FALSE(t.signed_volume.has_value());
}

TEST(MeshTopology, ThreeFacesOnOneEdgeAreNonManifold) {
  SurfaceMesh m;
  m.vertices.resize(3, 5);
  m.vertices << 0, 1, 0, 0, 0,  //
      0, 0, 1, -1, 0,           //
      0, 0, 0, 0, 1;
  m.triangles.resize(3, 3);
  m.triangles << 0, 0, 0,  //
      1, 3, 4,             //
      2, 1, 1;
  const MeshTopology t = ComputeMeshTopology(m);
  EXPECT_EQ(t.num_nonmanifold_edges, 1);
  EXPECT_EQ(t.num_boundary_edges, 6);
  EXPECT_FALSE(t.closed);
}

TEST(MeshTopology, DisjointBodiesAreSeparateComponentsAndVolumesAdd) {
  const SurfaceMesh a = Octahedron(1.0), b = Octahedron(0.5, {5, 0, 0});
  SurfaceMesh m;
  m.vertices.resize(3, 12);
  m.vertices << a.vertices, b.vertices;
  m.triangles.resize(3, 16);
  m.triangles << a.triangles, (b.triangles.array() + 6).matrix();
  const MeshTopology t = ComputeMeshTopology(m);
  EXPECT_EQ(t.num_components, 2);
  EXPECT_TRUE(t.closed);
  EXPECT_NEAR(*t.signed_volume, 4.0 / 3.0 * (1 + 0.125), 1e-12);
}

TEST(MeshTopology, SummaryStatesTheFacts) {
  const std::string s = MeshTopologySummary(ComputeMeshTopology(Octahedron(1.0)));
  EXPECT_THAT(s, HasSubstr("vertices 6, triangles 8, edges 12"));
  EXPECT_THAT(s, HasSubstr("boundary edges 0, non-manifold edges 0"));
  EXPECT_THAT(s, HasSubstr("connected components 1"));
  EXPECT_THAT(s, HasSubstr("closed, enclosed volume 1.33333 m^3"));
}

}  // namespace
}  // namespace deformplan
