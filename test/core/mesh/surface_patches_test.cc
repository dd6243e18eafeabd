#include "core/mesh/surface_patches.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/mesh/box_tet_mesh.h"

namespace deformplan {
namespace {

Eigen::Vector3d AreaVector(const TetMesh& mesh, const SurfacePatches& patches, int k) {
  const Eigen::Vector3d a = mesh.rest.col(patches.triangles(0, k));
  return 0.5 * (mesh.rest.col(patches.triangles(1, k)) - a)
                   .cross(mesh.rest.col(patches.triangles(2, k)) - a);
}

// A 2 × 3 × 1-cell box: 4 (nx ny + ny nz + nz nx) boundary triangles whose areas add up to the
// box's surface, each pointing away from the box; by the divergence theorem Σ A n = 0 and
// ⅓ Σ A (x̄ · n) is the volume.
TEST(SurfacePatches, BoxBoundaryIsComplete_Outward_AndEnclosesTheVolume) {
  const Eigen::Vector3d size(0.4, 0.3, 0.1);
  const TetMesh mesh = MakeBoxTetMesh({2, 3, 1}, size, Eigen::Vector3d(1.0, -2.0, 0.5));
  const StatusOr<SurfacePatches> patches = ExtractSurfacePatches(mesh);
  ASSERT_TRUE(patches.ok()) << patches.status().message();
  const SurfacePatches& p = patches.value();
  ASSERT_EQ(p.num_patches(), 4 * (2 * 3 + 3 * 1 + 1 * 2));
  const double surface = 2.0 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
  EXPECT_NEAR(p.rest_areas.sum(), surface, 1e-12);
  const Eigen::Vector3d centre = Eigen::Vector3d(1.0, -2.0, 0.5) + size / 2.0;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double volume = 0.0;
  for (int k = 0; k < p.num_patches(); ++k) {
    const Eigen::Vector3d n = AreaVector(mesh, p, k);
    EXPECT_NEAR(n.norm(), p.rest_areas[k], 1e-15);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) centroid += mesh.rest.col(p.triangles(a, k)) / 3.0;
    EXPECT_GT(n.dot(centroid - centre), 0.0) << "patch " << k << " points inward";
    total += n;
    volume += centroid.dot(n) / 3.0;
  }
  EXPECT_LT(total.norm(), 1e-14);
  EXPECT_NEAR(volume, size.prod(), 1e-12);
}

TEST(SurfacePatches, SingleTetHasItsFourFacesOutward) {
  TetMesh mesh;
  mesh.rest = Eigen::Matrix3d::Identity();
  mesh.rest.conservativeResize(3, 4);
  mesh.rest.col(3).setZero();
  mesh.tets.resize(4, 1);
  mesh.tets << 3, 0, 1, 2;  // x0 = origin, x1..x3 = unit axes: positively oriented.
  const StatusOr<SurfacePatches> patches = ExtractSurfacePatches(mesh);
  ASSERT_TRUE(patches.ok()) << patches.status().message();
  ASSERT_EQ(patches.value().num_patches(), 4);
  const Eigen::Vector3d inside(0.1, 0.1, 0.1);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d corner = mesh.rest.col(patches.value().triangles(0, k));
    EXPECT_GT(AreaVector(mesh, patches.value(), k).dot(corner - inside), 0.0) << "patch " << k;
  }
}

TEST(SurfacePatches, RejectsAFaceSharedByThreeTetsAndAnEmptyMesh) {
  TetMesh mesh;
  mesh.rest.resize(3, 6);
  mesh.rest << 0, 1, 0, 0, 0, 0.3,  //
      0, 0, 1, 0, 0, 0.3,           //
      0, 0, 0, 1, -1, 0.5;
  mesh.tets.resize(4, 3);
  mesh.tets << 0, 0, 0,  //
      1, 2, 1,           //
      2, 1, 2,           //
      3, 4, 5;
  const StatusOr<SurfacePatches> patches = ExtractSurfacePatches(mesh);
  ASSERT_FALSE(patches.ok());
  EXPECT_NE(patches.status().message().find("face (0, 1, 2)"), std::string::npos)
      << patches.status().message();
  EXPECT_FALSE(ExtractSurfacePatches(TetMesh{Eigen::Matrix3Xd(3, 0), Eigen::Matrix4Xi(4, 0)}).ok());
}

}  // namespace
}  // namespace deformplan
