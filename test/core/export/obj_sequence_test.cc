#include "core/export/obj_sequence.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "test/testing/tiny_animation.h"

namespace deformplan {
namespace {

struct ParsedObj {
  std::vector<Eigen::Vector3d> v, vn;
  std::vector<std::string> faces;  // The text after "f ".
};

ParsedObj ParseObj(const std::string& text) {
  ParsedObj obj;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    Eigen::Vector3d x;
    if (tag == "v" && in >> x.x() >> x.y() >> x.z()) obj.v.push_back(x);
    if (tag == "vn" && in >> x.x() >> x.y() >> x.z()) obj.vn.push_back(x);
    if (tag == "f") obj.faces.push_back(line.substr(2));
  }
  return obj;
}

TEST(AnimationToObjSequence, OneFilePerFrameWithPositionsNormalsAndFaces) {
  const SurfaceAnimation animation = testing_util::MakeTinyAnimation(5);
  SceneGeometry geometry;
  geometry.obstacles.push_back({animation.rest, animation.triangles});
  geometry.obstacles.push_back({animation.rest * 2, animation.triangles});
  const ExportFiles files = AnimationToObjSequence(animation, geometry, 0.05);
  ASSERT_EQ(files.size(), 6u);
  for (int i : {0, 2, 4}) {
    EXPECT_EQ(files[i].first, "obj/frame_000" + std::to_string(i) + ".obj");
    const ParsedObj obj = ParseObj(files[i].second);
    ASSERT_EQ(obj.v.size(), 4u);
    ASSERT_EQ(obj.vn.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      EXPECT_LT((obj.v[k] - animation.positions[i].col(k)).norm(), 1e-8) << i << " " << k;
      EXPECT_LT((obj.vn[k] - animation.normals[i].col(k)).norm(), 1e-8) << i << " " << k;
    }
    ASSERT_EQ(obj.faces.size(), 4u);
    EXPECT_EQ(obj.faces[0], "1//1 3//3 2//2");  // The first triangle (0, 2, 1), 1-based.
  }
  EXPECT_EQ(files[5].first, "obj/environment.obj");
  const ParsedObj environment = ParseObj(files[5].second);
  ASSERT_EQ(environment.v.size(), 8u);
  EXPECT_LT((environment.v[5] - 2 * animation.rest.col(1)).norm(), 1e-8);
  ASSERT_EQ(environment.faces.size(), 8u);
  EXPECT_EQ(environment.faces[4], "5 7 6");  // The second obstacle's indices are shifted.
}

TEST(AnimationToObjSequence, NoEnvironmentFileWithoutGeometry) {
  const ExportFiles files =
      AnimationToObjSequence(testing_util::MakeTinyAnimation(3), SceneGeometry(), 0.05);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files.back().first, "obj/frame_0002.obj");
}

}  // namespace
}  // namespace deformplan
