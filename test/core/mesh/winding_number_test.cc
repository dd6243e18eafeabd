#include "core/mesh/winding_number.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test/testing/procedural_surfaces.h"
#include "test/testing/seeded_random.h"

namespace deformplan {
namespace {

using testing_util::Concatenate;
using testing_util::MakeBoxSurface;
using testing_util::MakeOpenBoxSurface;
using testing_util::MakeUvSphere;

TEST(WindingNumber, ExactSumIsOneInsideAndZeroOutsideAClosedSurface) {
  const WindingNumber w(MakeUvSphere({0, 0, 0}, 1.0, 16, 32));
  EXPECT_NEAR(w.EvaluateExact({0.1, -0.2, 0.3}), 1.0, 1e-12);
  EXPECT_NEAR(w.EvaluateExact({0.0, 0.0, 0.9}), 1.0, 1e-12);
  EXPECT_NEAR(w.EvaluateExact({1.5, 0.0, 0.0}), 0.0, 1e-12);
  EXPECT_NEAR(w.EvaluateExact({-4.0, 3.0, 7.0}), 0.0, 1e-12);
}

// From the center of a cube each face subtends 4π / 6, so with one face missing w = 5/6.
TEST(WindingNumber, OpenBoxCenterSeesFiveSixthsOfTheSphere) {
  const WindingNumber w(MakeOpenBoxSurface({0, 0, 0}, {1, 1, 1}));
  EXPECT_NEAR(w.EvaluateExact({0.5, 0.5, 0.5}), 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(w.Evaluate(Eigen::Vector3d(0.5, 0.5, 0.5)), 5.0 / 6.0, 1e-12);  // Leaf: exact.
}

TEST(WindingNumber, OverlappingPartsAddUp) {
  const WindingNumber w(
      Concatenate(MakeUvSphere({0, 0, 0}, 1.0, 12, 24), MakeUvSphere({1, 0, 0}, 1.0, 12, 24)));
  EXPECT_NEAR(w.EvaluateExact({0.5, 0.0, 0.0}), 2.0, 1e-12);
  EXPECT_NEAR(w.EvaluateExact({-0.5, 0.0, 0.0}), 1.0, 1e-12);
}

// With the default far-field ratio 3 the tree stays within 2e-2 of the exact sum everywhere,
// also close to the surface, where the threshold 0.5 is decided.
TEST(WindingNumber, HierarchicalEvaluationMatchesTheExactSum) {
  const SurfaceMesh surface = Concatenate(MakeUvSphere({0, 0, 0}, 1.0, 24, 48),
                                          MakeOpenBoxSurface({0.5, -0.5, -0.5}, {2, 0.5, 0.5}));
  const WindingNumber w(surface);
  std::mt19937 rng(7);
  const Eigen::Matrix3Xd points = testing_util::RandomUniformMatrix(3, 2000, 2.5, &rng);
  const Eigen::VectorXd fast = w.Evaluate(points);
  double max_error = 0;
  for (int i = 0; i < points.cols(); ++i)
    max_error = std::max(max_error, std::abs(fast[i] - w.EvaluateExact(points.col(i))));
  EXPECT_LT(max_error, 2e-2);
  EXPECT_GT(max_error, 0.0) << "the far field was never used: the test exercises nothing";
}

}  // namespace
}  // namespace deformplan
