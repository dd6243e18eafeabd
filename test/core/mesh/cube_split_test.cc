#include "core/mesh/cube_split.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

int Det(const CubeSplitTet& t) { return (t[1] - t[0]).dot((t[2] - t[0]).cross(t[3] - t[0])); }

// A triangle as its sorted lattice points, comparable across tets and cells.
using Face = std::array<std::array<int, 3>, 3>;
Face FaceOf(const Eigen::Vector3i& a, const Eigen::Vector3i& b, const Eigen::Vector3i& c) {
  Face f = {{{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}, {c.x(), c.y(), c.z()}}};
  std::sort(f.begin(), f.end());
  return f;
}

class CubeSplitTest : public ::testing::TestWithParam<CubeSplit> {};

// The tets fill the cube exactly: positive, with volumes (det / 6) summing to the cube's 8.
TEST_P(CubeSplitTest, TetsArePositiveAndFillTheCube) {
  int sum = 0;
  for (const CubeSplitTet& tet : CubeSplitTets(GetParam())) {
    EXPECT_GT(Det(tet), 0);
    for (const Eigen::Vector3i& p : tet) EXPECT_TRUE(((p.array() >= 0) && (p.array() <= 2)).all());
    sum += Det(tet);
  }
  EXPECT_EQ(sum, 6 * 8);
}

// In a 2 × 2 × 2 block of cubes every triangle is shared by two tets, except those on the
// block's outside, which have one: the split conforms across neighbouring cubes.
TEST_P(CubeSplitTest, NeighbouringCubesShareTheirFaceTriangles) {
  std::map<Face, int> count;
  for (int cell = 0; cell < 8; ++cell) {
    const Eigen::Vector3i base = 2 * Eigen::Vector3i(cell & 1, (cell >> 1) & 1, cell >> 2);
    for (const CubeSplitTet& tet : CubeSplitTets(GetParam())) {
      for (int skip = 0; skip < 4; ++skip) {
        Eigen::Vector3i p[3];
        for (int k = 0, n = 0; k < 4; ++k)
          if (k != skip) p[n++] = base + tet[k];
        ++count[FaceOf(p[0], p[1], p[2])];
      }
    }
  }
  int outside = 0;
  for (const auto& [face, n] : count) {
    bool on_block_side = false;
    for (int a = 0; a < 3; ++a) {
      const bool all_lo = face[0][a] == 0 && face[1][a] == 0 && face[2][a] == 0;
      const bool all_hi = face[0][a] == 4 && face[1][a] == 4 && face[2][a] == 4;
      on_block_side = on_block_side || all_lo || all_hi;
    }
    EXPECT_EQ(n, on_block_side ? 1 : 2);
    outside += on_block_side;
  }
  // Each of the block's 24 cube faces is cut into two (Freudenthal) or four (centred) triangles.
  const int per_face = GetParam() == CubeSplit::kCentred ? 4 : 2;
  EXPECT_EQ(outside, 24 * per_face);
}

INSTANTIATE_TEST_SUITE_P(Splits, CubeSplitTest,
                         ::testing::Values(CubeSplit::kFreudenthal, CubeSplit::kCentred),
                         [](const ::testing::TestParamInfo<CubeSplit>& info) {
                           return std::string(CubeSplitName(info.param));
                         });

TEST(CubeSplit, CountsAndNames) {
  EXPECT_EQ(CubeSplitTets(CubeSplit::kFreudenthal).size(), 6u);
  EXPECT_EQ(CubeSplitTets(CubeSplit::kCentred).size(), 24u);
  for (CubeSplit split : {CubeSplit::kFreudenthal, CubeSplit::kCentred})
    EXPECT_EQ(CubeSplitFromName(CubeSplitName(split)), split);
  EXPECT_FALSE(CubeSplitFromName("centred").has_value());
}

}  // namespace
}  // namespace deformplan
