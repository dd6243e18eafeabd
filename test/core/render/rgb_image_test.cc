#include "core/render/rgb_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(EvenlySpacedFrames, IncludesTheEndsAndSpacesEvenly) {
  EXPECT_THAT(EvenlySpacedFrames(41, 5), testing::ElementsAre(0, 10, 20, 30, 40));
  EXPECT_THAT(EvenlySpacedFrames(4, 4), testing::ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(EvenlySpacedFrames(10, 3), testing::ElementsAre(0, 5, 9));  // 4.5 rounds to 5
  EXPECT_THAT(EvenlySpacedFrames(7, 1), testing::ElementsAre(0));
}

TEST(Strip, PlacesImagesSideBySideWithWhiteGaps) {
  RgbImage a(3, 2), b(4, 2);
  a.at(2, 1)[0] = 10;  // last column of a
  b.at(0, 0)[1] = 20;  // first column of b
  const RgbImage strip = Strip({a, b}, 2);
  EXPECT_EQ(strip.width, 3 + 2 + 4);
  EXPECT_EQ(strip.height, 2);
  EXPECT_EQ(strip.at(2, 1)[0], 10);
  EXPECT_EQ(strip.at(3, 0)[0], 255);  // gap
  EXPECT_EQ(strip.at(4, 1)[2], 255);
  EXPECT_EQ(strip.at(5, 0)[1], 20);
  EXPECT_EQ(strip.at(5, 0)[0], 0);
}

TEST(RgbImage, SetLinearEncodesSrgb) {
  RgbImage image(1, 1);
  image.SetLinear(0, 0, Eigen::Vector3f(0.0f, 1.0f, 0.5f));
  EXPECT_EQ(image.at(0, 0)[0], 0);
  EXPECT_EQ(image.at(0, 0)[1], 255);
  // sRGB of linear 0.5 is 0.7354 → 188.
  EXPECT_EQ(image.at(0, 0)[2], 188);
}

}  // namespace
}  // namespace deformplan
