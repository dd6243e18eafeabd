#include "core/mesh/vertex_thinning.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <set>

namespace deformplan {
namespace {

TEST(ThinVertices, ZeroSpacingKeepsEveryVertexSorted) {
  Eigen::Matrix3Xd positions = Eigen::Matrix3Xd::Random(3, 5);
  EXPECT_EQ(ThinVertices(positions, {4, 0, 2}, 0.0), (std::vector<int>{0, 2, 4}));
}

// A 10 × 10 × 1 grid of points 1 cm apart thinned to 4.2 cm cubes (no point on a cube's
// face): cubes [0, 4.2), [4.2, 8.4), [8.4, 12.6) cm per axis hold points 0–4, 5–8 and 9, and
// the points nearest their centres 2.1, 6.3 and 10.5 cm are 2, 6 and 9.
TEST(ThinVertices, KeepsOnePerCubeNearestItsCentre) {
  Eigen::Matrix3Xd positions(3, 100);
  std::vector<int> all(100);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) positions.col(10 * i + j) = Eigen::Vector3d(0.01 * i, 0.01 * j, 0);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(ThinVertices(positions, all, 0.042),
            (std::vector<int>{22, 26, 29, 62, 66, 69, 92, 96, 99}));
}

// On random points: every dropped point shares a cube with a kept one, so it is within
// √3 · spacing of it, and no two kept points share a cube; the result is a subset.
TEST(ThinVertices, EveryDroppedVertexIsNearAKeptOne) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::Matrix3Xd positions(3, 2000);
  for (int v = 0; v < positions.cols(); ++v)
    positions.col(v) = Eigen::Vector3d(uniform(random), uniform(random), 0.1 * uniform(random));
  std::vector<int> all(positions.cols());
  std::iota(all.begin(), all.end(), 0);
  const double spacing = 0.2;
  const std::vector<int> kept = ThinVertices(positions, all, spacing);
  EXPECT_LT(kept.size(), all.size());
  EXPECT_GE(kept.size(), 100u);  // 10 × 10 × 1 cubes at least are occupied.
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  const std::set<int> kept_set(kept.begin(), kept.end());
  EXPECT_EQ(kept_set.size(), kept.size());
  for (int v : all) {
    double nearest = 1e9;
    for (int k : kept) nearest = std::min(nearest, (positions.col(v) - positions.col(k)).norm());
    EXPECT_LE(nearest, std::sqrt(3.0) * spacing) << v;
  }
}

TEST(ThinVertices, SubsetOfTheGivenVertices) {
  Eigen::Matrix3Xd positions = Eigen::Matrix3Xd::Random(3, 50);
  const std::vector<int> some = {1, 3, 5, 7, 11, 13, 17, 19, 23};
  for (int v : ThinVertices(positions, some, 0.5))
    EXPECT_NE(std::find(some.begin(), some.end(), v), some.end()) << v;
}

}  // namespace
}  // namespace deformplan
