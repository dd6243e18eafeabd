#include "solvers/random_guess.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solvers/initial_guess.h"
#include "solvers/modal_scale.h"
#include "test/testing/box_swimmer_plan.h"

namespace deformplan {
namespace {

using testing_util::SwimmerPlan;

TEST(RandomGuess, SameSeedSameBitsOtherSeedOtherPoses) {
  SwimmerPlan s(-1.0);
  RandomGuessOptions options;
  options.seed = 7;
  options.translation = 0.01;
  options.rotation = 0.02;
  const Trajectory a = RandomGuess(s.plan, options);
  const Trajectory b = RandomGuess(s.plan, options);
  ASSERT_EQ(a.rows(), s.plan.dof());
  ASSERT_EQ(a.cols(), s.plan.num_frames + 1);
  EXPECT_TRUE((a.array() == b.array()).all());  // Bit for bit, not within a tolerance.
  options.seed = 8;
  const Trajectory c = RandomGuess(s.plan, options);
  EXPECT_GT((a.rightCols(s.plan.num_frames) - c.rightCols(s.plan.num_frames)).cwiseAbs().minCoeff(), 0.0);
}

TEST(RandomGuess, FrameZeroIsTheStartAndEveryOtherFrameItsOwnPose) {
  SwimmerPlan s(-1.0);
  RandomGuessOptions options;
  options.translation = 0.01;
  const Trajectory frames = RandomGuess(s.plan, options);
  EXPECT_TRUE((frames.col(0).array() == s.plan.initial.array()).all());
  const FrameLayout layout = s.plan.model->layout();
  for (int i = 1; i <= s.plan.num_frames; ++i) {
    const Eigen::VectorXd offset = frames.col(i) - s.plan.initial;
    EXPECT_GT(offset.head(layout.r).norm(), 0.0) << i;
    EXPECT_LE(offset.segment<3>(layout.c()).cwiseAbs().maxCoeff(), 0.01) << i;
    EXPECT_EQ(offset.segment<3>(layout.w()).norm(), 0.0) << i;  // rotation 0: no offset.
    if (i > 1) {
      EXPECT_GT((frames.col(i) - frames.col(i - 1)).head(layout.r).norm(), 0.0) << i;
    }
  }
}

// The stated scale: the mass-weighted RMS vertex displacement of a frame's deformation,
// averaged over frames, is amplitude · L. The modes are mass-orthonormal, so it is
// |u_i| / √M; each u_k is uniform with variance (amplitude L / (√r d_k))², whose mean over
// 2,000 frames lands within 5% (the mean square's standard error is 0.8% here).
TEST(RandomGuess, DeformsByTheStatedFractionOfTheBodySize) {
  SwimmerPlan s(-1.0);
  s.plan.num_frames = 2000;
  RandomGuessOptions options;
  options.amplitude = 0.03;
  const Trajectory frames = RandomGuess(s.plan, options);
  const int r = s.plan.model->num_modes();
  const ModalScales scales = ComputeModalScales(*s.plan.model, s.plan.initial);
  double mean_square = 0;
  for (int i = 1; i <= s.plan.num_frames; ++i)
    mean_square += frames.col(i).head(r).cwiseProduct(scales.displacement).squaredNorm();
  mean_square /= s.plan.num_frames;
  const double expected = options.amplitude * s.plan.body_size;
  EXPECT_NEAR(std::sqrt(mean_square), expected, 0.05 * expected);
}

TEST(RandomGuess, PlanarModeKeepsTheOutOfPlaneCoordinates) {
  SwimmerPlan s(-1.0);
  s.plan.planar_normal = Eigen::Vector3d::UnitZ();
  RandomGuessOptions options;
  options.translation = 0.05;
  options.rotation = 0.1;
  const Trajectory frames = RandomGuess(s.plan, options);
  for (const int row : OutOfPlaneCoordinates(s.plan.model->layout(), *s.plan.planar_normal))
    EXPECT_TRUE((frames.row(row).array() == s.plan.initial[row]).all()) << row;
  const int c = s.plan.model->layout().c();
  EXPECT_GT(frames.row(c).cwiseAbs().maxCoeff(), 0.0);  // In-plane x moves.
}

TEST(RandomGuessOptions, RejectsNegativeOrNonFiniteSizes) {
  std::string why;
  RandomGuessOptions options;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  options.amplitude = -0.1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("amplitude"), std::string::npos) << why;
  options = RandomGuessOptions();
  options.rotation = std::nan("");
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("rotation"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
