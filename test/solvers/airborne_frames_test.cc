#include "solvers/airborne_frames.h"

#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(AirborneFrames, LongestRunAtOrAboveOneCentimetre) {
  // Frames 1–2 clear, frame 3 at 9.9 mm (not airborne), frames 4–7 clear (one exactly 1 cm).
  const std::vector<double> clearance = {0.0, 0.02, 0.5, 0.0099, 0.01, 0.3, 0.3, 0.02, -0.001};
  EXPECT_EQ(LongestAirborneRun(clearance), 4);
  EXPECT_EQ(LongestAirborneRun(clearance, 0.025), 3);
  EXPECT_EQ(LongestAirborneRun({}), 0);
  EXPECT_EQ(LongestAirborneRun({0.0, 0.001, 0.0}), 0);
}

}  // namespace
}  // namespace deformplan
