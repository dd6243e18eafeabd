#include "solvers/touch_continuation.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(TouchContinuation, NarrowsGeometricallyToTheFinalDistanceAndStaysThere) {
  TouchContinuation touch;
  touch.final_distance = 0.001;
  touch.iterations = 4;
  EXPECT_DOUBLE_EQ(touch.DistanceAt(0.01, 0), 0.01);
  // Each step divides by (10)^(1/4).
  for (int k = 1; k <= 4; ++k)
    EXPECT_NEAR(touch.DistanceAt(0.01, k) / touch.DistanceAt(0.01, k - 1), std::pow(0.1, 0.25),
                1e-12);
  EXPECT_DOUBLE_EQ(touch.DistanceAt(0.01, 4), 0.001);
  EXPECT_DOUBLE_EQ(touch.DistanceAt(0.01, 100), 0.001);
}

TEST(TouchContinuation, ZeroIterationsOrAFinalDistanceAboveTheStartMeanNoRamp) {
  TouchContinuation now;
  now.iterations = 0;
  EXPECT_DOUBLE_EQ(now.DistanceAt(0.01, 0), now.final_distance);
  TouchContinuation wide;
  wide.final_distance = 0.05;
  for (int k : {0, 5, 50}) EXPECT_DOUBLE_EQ(wide.DistanceAt(0.01, k), 0.01);
  EXPECT_FALSE(wide.Narrows(0.01));
  EXPECT_FALSE(TouchContinuation().Narrows(0.01));  // Off by default at the 1 cm start.
  TouchContinuation narrow;
  narrow.final_distance = 0.0015;
  EXPECT_TRUE(narrow.Narrows(0.01));
}

TEST(TouchContinuation, RejectsANonPositiveDistanceAndNegativeIterations) {
  std::string why;
  TouchContinuation touch;
  EXPECT_TRUE(touch.IsValid(&why)) << why;
  for (double bad : {0.0, -1e-3, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    touch.final_distance = bad;
    EXPECT_FALSE(touch.IsValid(&why));
    EXPECT_NE(why.find("final_distance"), std::string::npos) << why;
  }
  touch = TouchContinuation();
  touch.iterations = -1;
  EXPECT_FALSE(touch.IsValid(&why));
  EXPECT_NE(why.find("iterations"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
