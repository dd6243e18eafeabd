#include "core/mesh/sphere_surface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/mesh_topology.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

TEST(SphereSurface, IsAClosedOutwardSphereOfItsRadius) {
  SphereSurfaceOptions options;
  options.rings = 15;
  options.segments = 32;
  const StatusOr<SurfaceMesh> sphere = MakeSphereSurface(options);
  ASSERT_TRUE(sphere.ok()) << sphere.status().message();
  EXPECT_EQ(sphere.value().num_vertices(), 15 * 32 + 2);
  EXPECT_EQ(sphere.value().num_triangles(), 2 * 15 * 32);
  const MeshTopology t = ComputeMeshTopology(sphere.value());
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.num_nonmanifold_edges, 0);
  EXPECT_EQ(t.num_misoriented_edges, 0);
  EXPECT_EQ(t.num_components, 1);
  EXPECT_EQ(t.num_vertices - t.num_edges + t.num_triangles, 2);
  for (int j = 0; j < sphere.value().num_vertices(); ++j)
    EXPECT_NEAR(sphere.value().vertices.col(j).norm(), options.radius, 1e-15);
  // An inscribed polyhedron: positive (outward) and a little below the ball's 4/3 π r³.
  const double ball = 4.0 / 3.0 * M_PI * std::pow(options.radius, 3);
  ASSERT_TRUE(t.signed_volume.has_value());
  EXPECT_LT(*t.signed_volume, ball);
  EXPECT_GT(*t.signed_volume, 0.97 * ball);
}

TEST(SphereSurface, RejectsInvalidOptionsNamingTheField) {
  SphereSurfaceOptions options;
  options.radius = -1;
  EXPECT_THAT(MakeSphereSurface(options).status().message(),
              HasSubstr("SphereSurfaceOptions.radius must be positive and finite, got -1"));
  options = SphereSurfaceOptions();
  options.segments = 2;
  EXPECT_THAT(MakeSphereSurface(options).status().message(), HasSubstr("segments must be >= 3"));
  options = SphereSurfaceOptions();
  options.rings = 0;
  EXPECT_THAT(MakeSphereSurface(options).status().message(), HasSubstr("rings must be >= 1"));
}

}  // namespace
}  // namespace deformplan
