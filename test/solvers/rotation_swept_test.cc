#include "solvers/rotation_swept.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

Eigen::Matrix3d Turn(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// A body turning by θ per frame about a fixed axis sweeps Nθ, past 2π as well: a start-to-end
// measure would report 0 after 20 frames.
TEST(RotationSwept, AccumulatesAFixedAxisTurnFrameToFrame) {
  const Eigen::Vector3d axis(1, 2, -2);
  const double step = 2 * M_PI / 20;
  for (const int frames : {20, 30}) {
    std::vector<Eigen::Matrix3d> rotations;
    for (int i = 0; i <= frames; ++i) rotations.push_back(Turn(i * step, axis));
    EXPECT_NEAR(RotationSwept(rotations), frames * step, 1e-10) << frames << " frames";
  }
}

TEST(RotationSwept, CountsAReversalBothWays) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(RotationSwept({Turn(0, z), Turn(0.3, z), Turn(-0.2, z)}), 0.3 + 0.5, 1e-12);
}

// On a plan: the box turns 0.1 rad per frame in w; a back-and-forth of w (0 and 0.4
// alternating) sweeps 0.4 per frame though the body ends where it began.
TEST(RotationSwept, ReadsThePlansRigidFrames) {
  testing_util::TinyContactPlan scene;
  Trajectory frames = scene.StaticStart();
  const int w = scene.model->layout().w();
  const int n = scene.plan.num_frames;
  for (int i = 0; i <= n; ++i) frames(w + 1, i) = 0.1 * i;
  EXPECT_NEAR(RotationSwept(scene.plan, frames), 0.1 * n, 1e-12);
  for (int i = 0; i <= n; ++i) frames(w + 1, i) = (i % 2 == 0) ? 0.0 : 0.4;
  EXPECT_NEAR(RotationSwept(scene.plan, frames), 0.4 * n, 1e-12);
  // A rotation vector and its 2π-longer twin are one pose.
  frames(w + 1, 1) = 0.4 - 2 * M_PI;
  EXPECT_NEAR(RotationSwept(scene.plan, frames), 0.4 * n, 1e-12);
}

}  // namespace
}  // namespace deformplan
