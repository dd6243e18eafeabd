#include "core/math/triangle_box_overlap.h"

#include <gtest/gtest.h>

namespace deformplan {
namespace {

const Eigen::Vector3d kCenter(0, 0, 0), kHalf(1, 1, 1);

Eigen::Matrix3d Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) {
  Eigen::Matrix3d t;
  t << a, b, c;
  return t;
}

TEST(TriangleBoxOverlap, CornerInsideOverlaps) {
  EXPECT_TRUE(TriangleOverlapsBox(Triangle({0.5, 0.5, 0.5}, {5, 0, 0}, {0, 5, 0}), kCenter, kHalf));
}

// No corner is inside the box, but the triangle cuts right through it.
TEST(TriangleBoxOverlap, LargeTriangleThroughTheBoxOverlaps) {
  EXPECT_TRUE(
      TriangleOverlapsBox(Triangle({-10, -10, 0}, {10, -10, 0}, {0, 10, 0}), kCenter, kHalf));
}

// The triangle's bounding box and plane (z = 0) both meet the box; only e_z × the edge on
// x + y = 3.5 separates them, since the box corner has x + y = 2 (3.6 when enlarged).
TEST(TriangleBoxOverlap, SeparatedOnlyByAnEdgeCrossAxis) {
  const Eigen::Matrix3d t = Triangle({0.5, 3, 0}, {3, 0.5, 0}, {3, 3, 0});
  EXPECT_FALSE(TriangleOverlapsBox(t, kCenter, kHalf));
  EXPECT_TRUE(TriangleOverlapsBox(t, kCenter, Eigen::Vector3d(1.8, 1.8, 1)));
}

TEST(TriangleBoxOverlap, TouchingAFaceCountsAndBeyondDoesNot) {
  EXPECT_TRUE(TriangleOverlapsBox(Triangle({1, 0, 0}, {3, 0, 0}, {1, 1, 0}), kCenter, kHalf));
  EXPECT_FALSE(
      TriangleOverlapsBox(Triangle({1.01, 0, 0}, {3, 0, 0}, {1.01, 1, 0}), kCenter, kHalf));
}

}  // namespace
}  // namespace deformplan
