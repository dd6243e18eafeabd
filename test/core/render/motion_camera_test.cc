#include "core/render/motion_camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

constexpr double kTol = 1e-12;

TEST(ChooseViewFrame, JumpInTheXzPlaneIsSeenFromMinusYWithZUp) {
  const ViewFrame frame = ChooseViewFrame(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -9.81),
                                          Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0.1, 0, 0));
  EXPECT_NEAR((frame.up - Eigen::Vector3d::UnitZ()).norm(), 0, kTol);
  EXPECT_NEAR((frame.side - Eigen::Vector3d(0, -1, 0)).norm(), 0, kTol);
}

TEST(ChooseViewFrame, SwimmerWithoutGravityIsSeenFromAboveItsPlane) {
  const ViewFrame frame = ChooseViewFrame(std::nullopt, Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-0.8, 0, 0));
  EXPECT_NEAR((frame.side - Eigen::Vector3d::UnitZ()).norm(), 0, kTol);
  // Up lies in the plane, across the travel, so the travel runs across the image.
  EXPECT_NEAR(std::abs(frame.up.dot(Eigen::Vector3d::UnitY())), 1, kTol);
}

TEST(ChooseViewFrame, FreeMotionIsSeenAcrossItsTravel) {
  const ViewFrame frame = ChooseViewFrame(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, -9.81),
                                          std::nullopt, Eigen::Vector3d(1, 1, 0.5));
  EXPECT_NEAR(frame.side.dot(Eigen::Vector3d(1, 1, 0).normalized()), 0, kTol);
  EXPECT_NEAR(frame.side.dot(frame.up), 0, kTol);
  EXPECT_NEAR(frame.side.norm(), 1, kTol);
  // No travel: still a horizontal side.
  const ViewFrame still = ChooseViewFrame(std::nullopt, Eigen::Vector3d(0, 0, -9.81), std::nullopt,
                                          Eigen::Vector3d::Zero());
  EXPECT_NEAR((still.side - Eigen::Vector3d(0, -1, 0)).norm(), 0, kTol);
}

TEST(MotionCamera, ElevationRaisesTheEyeAndAzimuthTurnsIt) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -0.2, 0), Eigen::Vector3d(1, 0.2, 1));
  const ViewFrame frame{Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, -1, 0)};
  ViewSettings settings;
  settings.elevation_deg = 30;
  const Camera camera = MotionCamera(box, frame, settings, 4.0 / 3.0);
  const Eigen::Vector3d view = (camera.eye - camera.target).normalized();
  EXPECT_NEAR(view.z(), 0.5, 1e-12);  // sin 30°
  EXPECT_NEAR(view.x(), 0, 1e-12);
  settings.azimuth_deg = 90;
  const Eigen::Vector3d turned = (MotionCamera(box, frame, settings, 4.0 / 3.0).eye - camera.target).normalized();
  EXPECT_NEAR(turned.x(), std::cos(M_PI / 6), 1e-12);  // −y turned counter-clockwise → +x
  std::string why;
  settings.elevation_deg = 90;
  EXPECT_FALSE(settings.IsValid(&why));
}

}  // namespace
}  // namespace deformplan
