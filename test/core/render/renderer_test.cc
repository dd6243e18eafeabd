#include "core/render/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/testing/body_pixels.h"
#include "test/testing/test_meshes.h"

namespace deformplan {
namespace {

using testing_meshes::MakeBoxSurface;

using testing_util::BodyPixels;
using testing_util::FindBody;

// A 0.2 m cube standing on the ground at the origin, seen from the side.
struct TinyScene {
  SurfaceMesh cube = MakeBoxSurface(Eigen::Vector3d(-0.1, -0.1, 0), Eigen::Vector3d(0.1, 0.1, 0.2));
  std::unique_ptr<Renderer> renderer;
  Camera camera;

  explicit TinyScene(const RenderOptions& options) {
    RenderWorld world;
    world.ground = GroundPlane();
    world.body_triangles = cube.triangles;
    world.num_body_vertices = cube.num_vertices();
    world.obstacles.push_back(
        MakeBoxSurface(Eigen::Vector3d(0.6, 0.3, 0), Eigen::Vector3d(0.8, 0.5, 0.3)));
    StatusOr<std::unique_ptr<Renderer>> made = Renderer::Create(std::move(world), options);
    CHECK(made.ok()) << made.status().message();
    renderer = std::move(made).value();
    camera.eye = Eigen::Vector3d(0.2, -2.5, 0.9);
    camera.target = Eigen::Vector3d(0.2, 0, 0.15);
  }

  RgbImage At(const Eigen::Vector3d& offset, const FrameOverlay& overlay = {}) {
    const Eigen::Matrix3Xd positions = cube.vertices.colwise() + offset;
    StatusOr<RgbImage> image = renderer->Render(camera, positions, Eigen::Matrix3Xd(), overlay);
    CHECK(image.ok()) << image.status().message();
    return std::move(image).value();
  }
};

TEST(Renderer, BodyPixelsMoveAsTheCentreOfMassMoves) {
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  TinyScene scene(options);
  const CameraView view(scene.camera, options.width, options.height);
  const Eigen::Vector3d c0(0, 0, 0.1);
  for (const Eigen::Vector3d& step : {Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d(0, 0, 0.25),
                                     Eigen::Vector3d(-0.2, 0, 0.1)}) {
    const BodyPixels before = FindBody(scene.At(Eigen::Vector3d::Zero()));
    const BodyPixels after = FindBody(scene.At(step));
    ASSERT_GT(before.count, 100);
    ASSERT_GT(after.count, 100);
    Eigen::Vector2d p0, p1;
    double depth;
    ASSERT_TRUE(view.Project(c0, &p0, &depth));
    ASSERT_TRUE(view.Project(c0 + step, &p1, &depth));
    const Eigen::Vector2d expected = p1 - p0;
    const Eigen::Vector2d moved = after.centroid - before.centroid;
    // Same direction, and the same length to within the perspective of a cube's visible faces.
    EXPECT_GT(moved.normalized().dot(expected.normalized()), 0.95) << step.transpose();
    EXPECT_NEAR(moved.norm(), expected.norm(), 0.2 * expected.norm()) << step.transpose();
  }
}

TEST(Renderer, ImageHasTheRequestedSizeAndShowsGroundSkyBodyAndShadow) {
  RenderOptions options;
  options.width = 200;
  options.height = 90;
  TinyScene scene(options);
  const RgbImage image = scene.At(Eigen::Vector3d::Zero());
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 90);
  ASSERT_EQ(image.pixels.size(), 3u * 200 * 90);
  // The top row is sky (blue above red), the bottom row ground (grey).
  const std::uint8_t* sky = image.at(5, 0);
  EXPECT_GT(sky[2], sky[0]);
  const std::uint8_t* ground = image.at(5, 89);
  EXPECT_LT(std::abs(int(ground[0]) - int(ground[2])), 20);
  EXPECT_GT(FindBody(image).count, 30);

  // With shadows off the ground is nowhere darker than with them on, and somewhere brighter.
  RenderOptions no_shadows = options;
  no_shadows.shadows = false;
  TinyScene unshadowed(no_shadows);
  const RgbImage bright = unshadowed.At(Eigen::Vector3d::Zero());
  int darker = 0;
  for (size_t k = 0; k < image.pixels.size(); ++k) {
    EXPECT_LE(image.pixels[k], bright.pixels[k]);
    if (image.pixels[k] + 10 < bright.pixels[k]) ++darker;
  }
  EXPECT_GT(darker, 50);
}

TEST(Renderer, BodyOutOfViewLeavesNoBodyPixels) {
  RenderOptions options;
  options.width = 80;
  options.height = 60;
  TinyScene scene(options);
  EXPECT_EQ(FindBody(scene.At(Eigen::Vector3d(0, 50, 0))).count, 0);
}

TEST(Renderer, OverlayDrawsThePathAndArrows) {
  RenderOptions options;
  options.width = 160;
  options.height = 120;
  TinyScene scene(options);
  FrameOverlay overlay;
  overlay.path.resize(3, 2);
  overlay.path << -0.5, 0.5, -0.3, -0.3, 0.45, 0.45;  // in front of the cube, above the ground
  overlay.arrows.push_back({Eigen::Vector3d(-0.4, -0.3, 0), Eigen::Vector3d(-0.4, -0.3, 0.3)});
  const RgbImage plain = scene.At(Eigen::Vector3d::Zero());
  const RgbImage drawn = scene.At(Eigen::Vector3d::Zero(), overlay);
  int blue = 0, red = 0;
  for (int y = 0; y < drawn.height; ++y)
    for (int x = 0; x < drawn.width; ++x) {
      const std::uint8_t* p = drawn.at(x, y);
      const std::uint8_t* q = plain.at(x, y);
      if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) continue;
      if (p[2] > p[0] + 60) ++blue;
      if (p[0] > p[1] + 100 && p[0] > p[2] + 100) ++red;
    }
  EXPECT_GT(blue, 50);
  EXPECT_GT(red, 10);
}

TEST(Renderer, RejectsBadGeometryAndPositions) {
  RenderWorld world;
  world.body_triangles = Eigen::Matrix3Xi::Constant(3, 1, 5);
  world.num_body_vertices = 3;
  StatusOr<std::unique_ptr<Renderer>> bad = Renderer::Create(world, RenderOptions());
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(), testing::HasSubstr("body_triangles"));
  world.body_triangles << 0, 1, 2;
  world.grid_spacing = 0;
  EXPECT_THAT(Renderer::Create(world, RenderOptions()).status().message(),
              testing::HasSubstr("grid_spacing"));
  world.grid_spacing = 0.1;
  RenderOptions options;
  options.width = 0;
  EXPECT_THAT(Renderer::Create(world, options).status().message(),
              testing::HasSubstr("image size"));
  StatusOr<std::unique_ptr<Renderer>> good = Renderer::Create(world, RenderOptions());
  ASSERT_TRUE(good.ok()) << good.status().message();
  EXPECT_THAT(good.value()->Render(Camera(), Eigen::Matrix3Xd::Zero(3, 4), {}, {}).status().message(),
              testing::HasSubstr("4 body positions"));
  Eigen::Matrix3Xd nan = Eigen::Matrix3Xd::Zero(3, 3);
  nan(1, 1) = std::nan("");
  EXPECT_FALSE(good.value()->Render(Camera(), nan, {}, {}).ok());
  EXPECT_THAT(good.value()
                  ->Render(Camera(), Eigen::Matrix3Xd::Zero(3, 3), Eigen::Matrix3Xd::Zero(3, 2), {})
                  .status()
                  .message(),
              testing::HasSubstr("2 normals"));
}

}  // namespace
}  // namespace deformplan
