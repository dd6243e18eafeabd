// Scene files from strangers: what is not a scene file, and values that used to pass as
// something else.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/scene.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

const std::string kScenes = std::string(DEFORMPLAN_SOURCE_DIR) + "/scenes";

std::string Scene(const std::string& task) {
  return R"({"body": {"mesh": "meshes/letter_t.obj"}, "task": )" + task + "}";
}

TEST(SceneInput, OnlyBoundedRegularFilesAreRead) {
  for (const auto& [path, why] : std::vector<std::pair<std::string, std::string>>{
           {"/dev/zero", "not a regular file"},
           {"/dev/null", "not a regular file"},
           {kScenes, "is a directory"},
           {kScenes + "/none.json", "no such file"}}) {
    StatusOr<deformplan::Scene> scene = LoadScene(path);
    ASSERT_FALSE(scene.ok()) << path;
    EXPECT_THAT(scene.status().message(), HasSubstr(path)) << path;
    EXPECT_THAT(scene.status().message(), HasSubstr(why)) << path;
  }
  const std::string big = std::string(DEFORMPLAN_BINARY_DIR) + "/scene_hostile_big.json";
  {
    std::ofstream out(big);
    out << "{\"x\": \"" << std::string(17 << 20, 'a') << "\"}";
  }
  StatusOr<deformplan::Scene> scene = LoadScene(big);
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("more than the limit"));
  std::filesystem::remove(big);
}

TEST(SceneInput, FramesBeyondIntAreRefusedNotWrapped) {
  StatusOr<deformplan::Scene> scene = ParseScene(
      Scene(R"({"com_target": {"point": [0, 0, 0], "frame": 4294967297}})"), kScenes, "wrap");
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("task.com_target.frame = 4294967297"));
  EXPECT_THAT(scene.status().message(), HasSubstr("32-bit"));
}

TEST(SceneInput, DuplicateKeysHugeNumbersAndDeepNestingAreErrors) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  for (const auto& [text, why] : std::vector<std::pair<std::string, std::string>>{
           {R"({"body": {"mesh": "meshes/letter_t.obj"}, "gravity": [0, 0, -1e400]})",
            "malformed JSON"},
           {R"({"body": {"mesh": "meshes/letter_t.obj", "num_modes": 4, "num_modes": 6}})",
            "'body.num_modes' appears twice"},
           {R"({"body": {"mesh": "meshes/letter_t.obj"}, "unknown": )" + deep + "}",
            "nested deeper"},
           {"[1, 2]", "a scene is a JSON object"}}) {
    StatusOr<deformplan::Scene> scene = ParseScene(text, kScenes, "hostile.json");
    ASSERT_FALSE(scene.ok()) << why;
    EXPECT_THAT(scene.status().message(), HasSubstr("hostile.json: ")) << why;
    EXPECT_THAT(scene.status().message(), HasSubstr(why));
  }
}

}  // namespace
}  // namespace deformplan
