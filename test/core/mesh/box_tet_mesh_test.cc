#include "core/mesh/box_tet_mesh.h"

#include <map>

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace deformplan {
namespace {

double SignedVolume(const TetMesh& m, int t) {
  Eigen::Matrix3d d;
  for (int k = 0; k < 3; ++k) d.col(k) = m.rest.col(m.tets(k + 1, t)) - m.rest.col(m.tets(0, t));
  return d.determinant() / 6.0;
}

TEST(BoxTetMesh, VolumesArePositiveAndSumToTheBox) {
  const TetMesh m = MakeBoxTetMesh({3, 2, 4}, {1.5, 0.5, 2.0}, {1, -1, 0});
  EXPECT_EQ(m.num_vertices(), 4 * 3 * 5);
  EXPECT_EQ(m.num_tets(), 6 * 24);
  double total = 0;
  for (int t = 0; t < m.num_tets(); ++t) {
    const double v = SignedVolume(m, t);
    EXPECT_GT(v, 0) << "tet " << t;
    total += v;
  }
  EXPECT_NEAR(total, 1.5 * 0.5 * 2.0, 1e-12);
  EXPECT_NEAR(m.rest.row(0).minCoeff(), 1.0, 1e-15);
  EXPECT_NEAR(m.rest.row(1).maxCoeff(), -0.5, 1e-15);
}

TEST(BoxTetMesh, IsConformingEveryInteriorFaceSharedByTwoTets) {
  const TetMesh m = MakeBoxTetMesh({3, 3, 3}, {1, 1, 1});
  std::map<std::array<int, 3>, int> face_count;
  for (int t = 0; t < m.num_tets(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      int n = 0;
      for (int c = 0; c < 4; ++c)
        if (c != skip) f[n++] = m.tets(c, t);
      std::sort(f.begin(), f.end());
      ++face_count[f];
    }
  int boundary = 0;
  for (const auto& [face, count] : face_count) {
    ASSERT_LE(count, 2);
    if (count == 1) ++boundary;
  }
  // A conforming split has exactly two boundary triangles per boundary square: 6 sides × 9 × 2.
  EXPECT_EQ(boundary, 6 * 9 * 2);
}

}  // namespace
}  // namespace deformplan
