#include "solvers/slip_ratio.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// A rigid disc of radius R rolls along +x by θ per frame (centre (Rθi, 0, R), rotation θi
// about +y); frame i's contact is the material point at the bottom at frame i + 1.
TEST(SlipRatio, APureRollSlipsOnlyByTheCycloidsChord) {
  const double radius = 0.3, theta = 2 * M_PI / 40;
  const int frames = 40;
  std::vector<std::vector<LoadedContactStep>> steps(frames);
  std::vector<Eigen::Vector3d> com;
  auto centre = [&](int i) { return Eigen::Vector3d(radius * theta * i, 0, radius); };
  auto turn = [&](int i) { return Eigen::AngleAxisd(theta * i, Eigen::Vector3d::UnitY()).toRotationMatrix(); };
  for (int i = 0; i <= frames; ++i) com.push_back(centre(i));
  for (int i = 0; i < frames; ++i) {
    const Eigen::Vector3d body = turn(i + 1).transpose() * Eigen::Vector3d(0, 0, -radius);
    steps[i].push_back({centre(i) + turn(i) * body, centre(i + 1) + turn(i + 1) * body, kUp, 10.0});
    EXPECT_NEAR(steps[i][0].after.z(), 0.0, 1e-15);
  }
  const SlipFigures slip = ComputeSlip(steps, com);
  EXPECT_NEAR(slip.com_path, 2 * M_PI * radius, 1e-12);
  ASSERT_TRUE(slip.slip_ratio.has_value());
  EXPECT_NEAR(*slip.slip_ratio, 1 - std::sin(theta) / theta, 1e-12);
  EXPECT_LT(*slip.slip_ratio, 0.005);
}

// A block sliding on its base: the contact goes as far as the centre of mass. A compression
// along the normal is not slip.
TEST(SlipRatio, APureSlideSlipsAllTheWayAndNormalMotionIsNotSlip) {
  std::vector<std::vector<LoadedContactStep>> steps(5);
  std::vector<Eigen::Vector3d> com;
  for (int i = 0; i <= 5; ++i) com.push_back(Eigen::Vector3d(0.02 * i, 0, 0.1));
  for (int i = 0; i < 5; ++i)
    steps[i].push_back({Eigen::Vector3d(0.02 * i, 0, 0.003), Eigen::Vector3d(0.02 * (i + 1), 0, 0), kUp, 5.0});
  ASSERT_TRUE(ComputeSlip(steps, com).slip_ratio.has_value());
  EXPECT_NEAR(*ComputeSlip(steps, com).slip_ratio, 1.0, 1e-12);
}

// Two loaded contacts, one slides 4 cm under 1 N, one stays under 3 N: the frame slips the
// force-weighted 1 cm. A body that does not move has no ratio.
TEST(SlipRatio, WeighsContactsByTheirForceAndHasNoRatioWithoutTravel) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const std::vector<std::vector<LoadedContactStep>> steps = {
      {{o, Eigen::Vector3d(0.04, 0, 0), kUp, 1.0}, {o, o, kUp, 3.0}}, {}};
  const SlipFigures slip = ComputeSlip(steps, {o, Eigen::Vector3d(0.02, 0, 0), Eigen::Vector3d(0.02, 0, 0)});
  EXPECT_NEAR(slip.slip_travel, 0.01, 1e-15);
  EXPECT_NEAR(*slip.slip_ratio, 0.5, 1e-12);
  EXPECT_FALSE(ComputeSlip(steps, {o, o, o}).slip_ratio.has_value());
}

// The plan's version: the box slides 1 cm per frame on a bottom vertex carrying half its
// weight (slip 1), except frame 5 where that vertex carries less than the loaded threshold.
TEST(SlipRatio, MeasuresThePlansLoadedContactsOnly) {
  testing_util::TinyContactPlan scene;
  const PlanProblem& plan = scene.plan;
  Trajectory frames = scene.StaticStart();
  const int x = scene.model->layout().c();
  for (int i = 0; i <= plan.num_frames; ++i) frames(x, i) += 0.01 * i;
  const Eigen::Matrix3Xd& rest = scene.model->centred_rest();
  int bottom = 0;
  for (int j = 0; j < rest.cols(); ++j)
    if (rest(2, j) < rest(2, bottom)) bottom = j;
  const double weight = scene.model->total_mass() * 9.81;
  PlanState state;
  state.contacts.assign(plan.num_frames, {bottom});
  state.forces.assign(plan.num_frames,
                      Eigen::Matrix3Xd::Zero(3, static_cast<int>(plan.contact_candidates.size())));
  for (int i = 0; i < plan.num_frames; ++i) state.forces[i](2, bottom) = 0.5 * weight;
  const SlipFigures all = ComputeSlip(plan, frames, state, 0.01 * weight);
  EXPECT_NEAR(all.slip_travel, 0.01 * plan.num_frames, 1e-12);
  EXPECT_NEAR(*all.slip_ratio, 1.0, 1e-12);
  state.forces[5](2, bottom) = 0.005 * weight;
  const SlipFigures unloaded = ComputeSlip(plan, frames, state, 0.01 * weight);
  EXPECT_NEAR(unloaded.slip_travel, 0.01 * (plan.num_frames - 1), 1e-12);
}

}  // namespace
}  // namespace deformplan
