#include "solvers/rotation_swept.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

// A body turning by θ per frame about a fixed axis sweeps Nθ, past 2π as well: a start-to-end
// measure would report 0 for the first case.
TEST(RotationSwept, AccumulatesAFixedAxisTurnFrameToFrame) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2).normalized();
  for (const int frames : {20, 30}) {
    std::vector<Eigen::Vector3d> w;
    const double step = 2 * M_PI / 20;
    for (int i = 0; i <= frames; ++i) w.push_back(std::remainder(i * step, 2 * M_PI) * axis);
    EXPECT_NEAR(RotationSwept(w), frames * step, 1e-10) << frames << " frames";
  }
}

// Back and forth counts both ways; a rotation vector and its 2π-shifted twin are one pose.
TEST(RotationSwept, CountsReversalsAndIgnoresEquivalentRotationVectors) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(RotationSwept({0.0 * z, 0.3 * z, -0.2 * z}), 0.3 + 0.5, 1e-12);
  EXPECT_NEAR(RotationSwept({3.0 * z, (3.0 - 2 * M_PI) * z}), 0.0, 1e-12);
}

TEST(RotationSwept, ReadsThePlansRigidFrames) {
  testing_util::TinyContactPlan scene;
  Trajectory frames = scene.StaticStart();
  const int w = scene.model->layout().w();
  for (int i = 0; i <= scene.plan.num_frames; ++i) frames(w + 1, i) = 0.1 * i;
  EXPECT_NEAR(RotationSwept(scene.plan, frames), 0.1 * scene.plan.num_frames, 1e-12);
}

}  // namespace
}  // namespace deformplan
