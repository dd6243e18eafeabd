#include "solvers/scene_body.h"

#include <string>

#include <gtest/gtest.h>

#include "core/base/binary_io.h"
#include "core/scene/scene.h"

namespace deformplan {
namespace {

const std::string kLetterT = DEFORMPLAN_SOURCE_DIR "/scenes/meshes/letter_t.obj";
const std::string kSwimmer = DEFORMPLAN_SOURCE_DIR "/scenes/meshes/swimmer.obj";

Scene SceneOf(const std::string& mesh, int num_modes) {
  const std::string json = R"({"body": {"mesh": ")" + mesh + R"(", "num_modes": )" +
                           std::to_string(num_modes) + R"(}, "horizon": {"frames": 4}})";
  StatusOr<Scene> scene = ParseScene(json, DEFORMPLAN_SOURCE_DIR, "s.json");
  CHECK(scene.ok()) << scene.status().message();
  return std::move(scene).value();
}

// What CheckBodyMatchesScene reads of a body made from `mesh` with the scene's material.
Body BodyOf(const std::string& mesh, int num_modes, const Scene& scene) {
  Body body;
  body.source_mesh = mesh;
  body.source_mesh_checksum = FileChecksum(mesh).value();
  body.modes.resize(30, num_modes);
  body.material = scene.body.material;
  return body;
}

void ExpectRefused(const Body& body, const Scene& scene, const std::string& expected) {
  const Status s = CheckBodyMatchesScene(body, scene, "b.body");
  ASSERT_FALSE(s.ok()) << expected;
  EXPECT_NE(s.message().find(expected), std::string::npos) << s.message();
  EXPECT_EQ(s.message().rfind("b.body does not match the scene: ", 0), 0u) << s.message();
}

TEST(SceneBody, AcceptsTheScenesOwnBody) {
  const Scene scene = SceneOf(kLetterT, 4);
  EXPECT_TRUE(CheckBodyMatchesScene(BodyOf(kLetterT, 4, scene), scene, "b.body").ok());
}

TEST(SceneBody, RefusesABodyOfAnotherMeshModeCountOrMaterialNamingBoth) {
  const Scene scene = SceneOf(kLetterT, 4);
  ExpectRefused(BodyOf(kLetterT, 7, scene), scene,
                "it has 7 modes, the scene's body.num_modes = 4");
  ExpectRefused(BodyOf(kSwimmer, 4, scene), scene,
                "it was made from '" + kSwimmer + "', whose bytes differ from the scene's "
                "body.mesh '" + kLetterT + "'");
  Body unknown = BodyOf(kLetterT, 4, scene);
  unknown.source_mesh_checksum = 0;  // Made from a surface in memory.
  ExpectRefused(unknown, scene, "whose bytes differ");
  Body softer = BodyOf(kLetterT, 4, scene);
  softer.material.youngs_modulus = 5e4;
  ExpectRefused(softer, scene,
                "body.material.youngs_modulus = 100000 in the scene, 50000 in the body");
}

}  // namespace
}  // namespace deformplan
