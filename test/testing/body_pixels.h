// Finding the body in a rendered image by its colour (core/render shades it orange; the ground
// is grey, the sky blue, the path blue, arrows red), for the renderer's and the tool's tests.
#ifndef DEFORMPLAN_TEST_TESTING_BODY_PIXELS_H_
#define DEFORMPLAN_TEST_TESTING_BODY_PIXELS_H_

#include <Eigen/Core>

#include "core/render/rgb_image.h"

namespace deformplan {
namespace testing_util {

// Orange: red well above green, green well above blue.
inline bool IsBodyPixel(const std::uint8_t* p) {
  return p[0] > 120 && p[0] > p[1] + 50 && p[1] > p[2] + 20;
}

struct BodyPixels {
  int count = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // Pixel coordinates, top-left origin.
};

inline BodyPixels FindBody(const RgbImage& image) {
  BodyPixels body;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (IsBodyPixel(image.at(x, y))) {
        ++body.count;
        body.centroid += Eigen::Vector2d(x + 0.5, y + 0.5);
      }
  if (body.count > 0) body.centroid /= body.count;
  return body;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_BODY_PIXELS_H_
