#include "core/mesh/tetrahedralize.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "test/testing/procedural_surfaces.h"
#include "test/testing/usable_body.h"

namespace deformplan {
namespace {

using testing_util::Concatenate;
using testing_util::ExpectUsableBody;
using testing_util::MakeBoxSurface;
using testing_util::MakeOpenBoxSurface;
using testing_util::MakeUvSphere;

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

// Every procedural case the voxel path promises to handle. The open box's kept cells contain
// the whole surface (zero embedding distance); closed surfaces are snapped, their boundary
// vertices on the surface and the boundary faces chords between them, so a surface vertex may
// lie outside, but within one cell h.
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
    const SurfaceEmbeddingReport& embedding = result.value().embedding_report;
    if (name == "open box") {
      EXPECT_EQ(embedding.num_outside, 0);
    } else {
      const double h = (surface.vertices.rowwise().maxCoeff() - surface.vertices.rowwise().minCoeff())
                           .maxCoeff() / options.voxel.resolution;
      std::printf("%s: %d surface vertices outside, at most %.3g h away\n", name.c_str(),
                  embedding.num_outside, embedding.max_distance / h);
      EXPECT_LE(embedding.max_distance, h);
    }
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
