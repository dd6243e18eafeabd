#include "core/scene/scene_environment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/test_meshes.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

const std::string kScenes = std::string(DEFORMPLAN_SOURCE_DIR) + "/scenes";

StatusOr<SurfaceMesh> LoadObj(const std::string& path) {
  SurfaceMesh mesh = testing_meshes::ReadTriangleObj(path);
  if (mesh.num_triangles() == 0) return Status::Error("no triangles");
  return mesh;
}

TEST(SceneEnvironment, PlacesTheGroundAndTheObstacles) {
  StatusOr<Scene> scene = ParseScene(R"({
    "body": {"mesh": "meshes/letter_t.obj"},
    "environment": {"ground": {"height": -1},
                    "obstacles": [{"mesh": "meshes/letter_t.obj", "translation": [3, 0, 0],
                                   "euler_deg": [0, 0, 90], "scale": [2, 2, 2]}]}})",
                                     kScenes);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  StatusOr<Environment> env = BuildEnvironment(scene.value().environment, &LoadObj);
  ASSERT_TRUE(env.ok()) << env.status().message();
  EXPECT_TRUE(env.value().has_ground());
  ASSERT_EQ(env.value().num_meshes(), 1);
  // The T's stem (x, y ∈ [-0.05, 0.05], z ∈ [0, 0.4]) scaled by 2 and moved to x = 3.
  EXPECT_TRUE(env.value().IsInside(Eigen::Vector3d(3, 0, 0.4)));
  EXPECT_FALSE(env.value().IsInside(Eigen::Vector3d(3, 0.2, 0.4)));
  // The bar (x ∈ [-0.2, 0.2] before the 90° turn about z) now lies along y.
  EXPECT_TRUE(env.value().IsInside(Eigen::Vector3d(3, 0.3, 0.9)));
  EXPECT_FALSE(env.value().IsInside(Eigen::Vector3d(3.3, 0, 0.9)));
  EXPECT_NEAR(env.value().SignedDistance(Eigen::Vector3d(10, 0, 0)), 1.0, 1e-12);  // Ground.
}

TEST(SceneEnvironment, NamesTheObstacleWhoseMeshFailsToLoad) {
  StatusOr<Scene> scene = ParseScene(R"({
    "body": {"mesh": "meshes/letter_t.obj"},
    "environment": {"obstacles": [{"mesh": "meshes/swimmer.obj"},
                                  {"mesh": "letter_t_jump.json"}]}})",
                                     kScenes);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  StatusOr<Environment> env = BuildEnvironment(scene.value().environment, &LoadObj);
  ASSERT_FALSE(env.ok());
  EXPECT_THAT(env.status().message(), HasSubstr("environment.obstacles[1].mesh"));
  EXPECT_THAT(env.status().message(), HasSubstr("no triangles"));
}

}  // namespace
}  // namespace deformplan
