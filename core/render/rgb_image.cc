#include "core/render/rgb_image.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glog/logging.h>

namespace deformplan {
namespace {

// The sRGB transfer curve tabulated at 4096 linear levels (a frame converts 300 000 pixels;
// pow per channel was a tenth of a frame's time). Steps of 1/4095 in linear light are finer
// than one 8-bit sRGB step everywhere above the darkest few codes.
constexpr int kLevels = 4096;

std::uint8_t SrgbByteOfLevel(int level) {
  const double c = double(level) / (kLevels - 1);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(255.0 * s));
}

const std::vector<std::uint8_t>& SrgbTable() {
  static const std::vector<std::uint8_t> table = [] {
    std::vector<std::uint8_t> t(kLevels);
    for (int k = 0; k < kLevels; ++k) t[k] = SrgbByteOfLevel(k);
    return t;
  }();
  return table;
}

}  // namespace

void RgbImage::SetLinear(int x, int y, const Eigen::Vector3f& linear) {
  const std::uint8_t* table = SrgbTable().data();
  std::uint8_t* p = at(x, y);
  for (int k = 0; k < 3; ++k) {
    const float c = std::clamp(linear[k], 0.0f, 1.0f);
    p[k] = table[static_cast<int>(c * (kLevels - 1) + 0.5f)];
  }
}

std::vector<int> EvenlySpacedFrames(int num_frames, int count) {
  CHECK_GE(count, 1);
  CHECK_LE(count, num_frames);
  std::vector<int> frames;
  if (count == 1) return {0};
  for (int k = 0; k < count; ++k)
    frames.push_back(static_cast<int>(std::lround(double(k) * (num_frames - 1) / (count - 1))));
  return frames;
}

RgbImage Strip(const std::vector<RgbImage>& images, int gap) {
  CHECK(!images.empty());
  CHECK_GE(gap, 0);
  int width = gap * (static_cast<int>(images.size()) - 1);
  for (const RgbImage& image : images) {
    CHECK_EQ(image.height, images.front().height);
    width += image.width;
  }
  RgbImage strip(width, images.front().height);
  std::fill(strip.pixels.begin(), strip.pixels.end(), 255);
  int x0 = 0;
  for (const RgbImage& image : images) {
    for (int y = 0; y < image.height; ++y)
      std::memcpy(strip.at(x0, y), image.at(0, y), 3 * static_cast<size_t>(image.width));
    x0 += image.width + gap;
  }
  return strip;
}

}  // namespace deformplan
