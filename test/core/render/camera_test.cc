#include "core/render/camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(CameraView, ProjectInvertsRayDirection) {
  Camera camera;
  camera.eye = Eigen::Vector3d(1, -4, 2);
  camera.target = Eigen::Vector3d(0.2, 0.1, 0.3);
  const CameraView view(camera, 320, 200);
  for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(160, 100),
                                      Eigen::Vector2d(300.25, 17.5)}) {
    const Eigen::Vector3d point = camera.eye + 2.5 * view.RayDirection(pixel.x(), pixel.y());
    Eigen::Vector2d back;
    double depth;
    ASSERT_TRUE(view.Project(point, &back, &depth));
    EXPECT_NEAR((back - pixel).norm(), 0, 1e-9);
    EXPECT_GT(depth, 0);
  }
  // The target is at the image centre; a point behind the eye does not project.
  Eigen::Vector2d centre;
  double depth;
  ASSERT_TRUE(view.Project(camera.target, &centre, &depth));
  EXPECT_NEAR((centre - Eigen::Vector2d(160, 100)).norm(), 0, 1e-9);
  EXPECT_FALSE(view.Project(2 * camera.eye - camera.target, &centre, &depth));
}

TEST(CameraView, ImageUpIsCameraUp) {
  Camera camera;  // looks along +y with z up
  camera.eye = Eigen::Vector3d(0, -3, 0);
  camera.target = Eigen::Vector3d::Zero();
  const CameraView view(camera, 100, 100);
  Eigen::Vector2d top, right;
  double depth;
  ASSERT_TRUE(view.Project(Eigen::Vector3d(0, 0, 0.5), &top, &depth));
  ASSERT_TRUE(view.Project(Eigen::Vector3d(0.5, 0, 0), &right, &depth));
  EXPECT_LT(top.y(), 50);    // up is toward the top row
  EXPECT_GT(right.x(), 50);  // +x is to the right when looking along +y with z up
}

TEST(FrameBox, EveryCornerIsInsideTheImage) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -0.2, 0), Eigen::Vector3d(3, 0.4, 1.5));
  for (double aspect : {0.5, 4.0 / 3.0, 3.0}) {
    const Camera camera = FrameBox(box, Eigen::Vector3d(0.3, -1, 0.4), Eigen::Vector3d::UnitZ(),
                                   40, aspect, 1.05);
    const int height = 300, width = static_cast<int>(aspect * height);
    const CameraView view(camera, width, height);
    for (int k = 0; k < 8; ++k) {
      Eigen::Vector2d p;
      double depth;
      const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
      ASSERT_TRUE(view.Project(corner, &p, &depth));
      EXPECT_GE(p.x(), 0) << "aspect " << aspect;
      EXPECT_LE(p.x(), width);
      EXPECT_GE(p.y(), 0);
      EXPECT_LE(p.y(), height);
    }
  }
}

TEST(Camera, RejectsDegenerateSettings) {
  std::string why;
  Camera camera;
  camera.target = camera.eye;
  EXPECT_FALSE(camera.IsValid(&why));
  camera = Camera();
  camera.up = camera.target - camera.eye;
  EXPECT_FALSE(camera.IsValid(&why));
  EXPECT_THAT(why, testing::HasSubstr("parallel"));
  camera = Camera();
  camera.fov_y_deg = 180;
  EXPECT_FALSE(camera.IsValid(&why));
}

}  // namespace
}  // namespace deformplan
