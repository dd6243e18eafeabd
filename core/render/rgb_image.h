// An 8-bit RGB raster and the strip of several frames side by side.
#ifndef DEFORMPLAN_CORE_RENDER_RGB_IMAGE_H_
#define DEFORMPLAN_CORE_RENDER_RGB_IMAGE_H_

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace deformplan {

// Row-major, top row first, 3 bytes per pixel (sRGB).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // 3 · width · height.

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(3 * static_cast<size_t>(w) * h, 0) {}

  std::uint8_t* at(int x, int y) { return &pixels[3 * (static_cast<size_t>(y) * width + x)]; }
  const std::uint8_t* at(int x, int y) const {
    return &pixels[3 * (static_cast<size_t>(y) * width + x)];
  }
  // Writes a linear colour in [0, 1]³ (clamped) as sRGB.
  void SetLinear(int x, int y, const Eigen::Vector3f& linear);
};

// `count` frame indices evenly spaced over 0 … num_frames − 1, first and last included
// (rounded to the nearest frame). CHECKs 1 ≤ count ≤ num_frames.
std::vector<int> EvenlySpacedFrames(int num_frames, int count);

// The images side by side, left to right, separated by `gap` white columns. CHECKs that all
// have the same height and that there is at least one.
RgbImage Strip(const std::vector<RgbImage>& images, int gap);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_RENDER_RGB_IMAGE_H_
