#include "core/render/png.h"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(Png, RoundTripsEveryPixelAtEveryCompressionLevel) {
  std::mt19937 rng(3);
  RgbImage image(37, 21);
  for (auto& byte : image.pixels) byte = static_cast<std::uint8_t>(rng() & 0xff);
  for (int level : {0, 1, 9}) {
    StatusOr<std::string> bytes = EncodePng(image, level);
    ASSERT_TRUE(bytes.ok()) << bytes.status().message();
    EXPECT_EQ(bytes.value().substr(1, 3), "PNG");
    StatusOr<RgbImage> back = DecodePng(bytes.value(), "memory");
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(back.value().width, 37);
    EXPECT_EQ(back.value().height, 21);
    EXPECT_EQ(back.value().pixels, image.pixels);
  }
}

TEST(Png, RejectsAnEmptyImageAndBytesThatAreNoPng) {
  EXPECT_FALSE(EncodePng(RgbImage()).ok());
  StatusOr<RgbImage> bad = DecodePng("not a png at all", "frame_0001.png");
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.status().message(), testing::HasSubstr("frame_0001.png"));
}

}  // namespace
}  // namespace deformplan
