#include "core/world/deforming_surface.h"

#include <random>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include "test/testing/test_meshes.h"

namespace deformplan {
namespace {

using testing_meshes::BruteTriangleSquaredDistance;
using testing_meshes::MakeLumpySphere;

// A large smooth deformation: bend, twist-like shear and a translation.
Eigen::Matrix3Xd Deform(const Eigen::Matrix3Xd& rest) {
  Eigen::Matrix3Xd x = rest;
  for (int j = 0; j < x.cols(); ++j) {
    const Eigen::Vector3d p = rest.col(j);
    x.col(j) = p + Eigen::Vector3d(0.3 * std::sin(2 * p.z()), 0.2 * p.x() * p.z(), 0.4 * p.y()) +
               Eigen::Vector3d(0.5, -0.2, 1.0);
  }
  return x;
}

// Brute-force distance from x to the triangles of (x_vertices, triangles) not in `excluded`.
double BruteDistance(const Eigen::Vector3d& x, const Eigen::Matrix3Xd& v,
                     const Eigen::Matrix3Xi& triangles, const std::set<int>& excluded = {}) {
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < triangles.cols(); ++t) {
    if (excluded.count(t)) continue;
    best = std::min(best, BruteTriangleSquaredDistance(x, v.col(triangles(0, t)),
                                                       v.col(triangles(1, t)),
                                                       v.col(triangles(2, t))));
  }
  return std::sqrt(best);
}

TEST(DeformingSurface, RefitFrameAnswersLikeARebuiltOne) {
  std::mt19937 rng(1);
  const SurfaceMesh rest = MakeLumpySphere(32, 16, 0.5, &rng);
  DeformingSurface surface(rest, 3);
  const Eigen::Matrix3Xd moved = Deform(rest.vertices);
  surface.Update(1, moved);
  DeformingSurface rebuilt({moved, rest.triangles}, 1);

  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d x = Eigen::Vector3d(u(rng), u(rng), u(rng)) + Eigen::Vector3d(0.5, -0.2, 1);
    const std::optional<SurfacePoint> refit = surface.ClosestPoint(1, x);
    const std::optional<SurfacePoint> fresh = rebuilt.ClosestPoint(0, x);
    ASSERT_TRUE(refit && fresh);
    EXPECT_EQ(refit->distance, fresh->distance);
    EXPECT_NEAR(refit->distance, BruteDistance(x, moved, rest.triangles), 1e-12);
    EXPECT_LT((refit->point - x).norm() - refit->distance, 1e-12);
    // The untouched frames still answer for the rest shape.
    EXPECT_NEAR(surface.ClosestPoint(0, x)->distance,
                BruteDistance(x, rest.vertices, rest.triangles), 1e-12);
  }
}

TEST(DeformingSurface, FramesUpdateInParallel) {
  std::mt19937 rng(4);
  const SurfaceMesh rest = MakeLumpySphere(24, 12, 0.5, &rng);
  const int frames = 8;
  DeformingSurface surface(rest, frames);
  auto positions = [&](int i) -> Eigen::Matrix3Xd {
    return (rest.vertices * (1 + 0.1 * i)).colwise() + Eigen::Vector3d(0.2 * i, 0, 0);
  };
  tbb::parallel_for(0, frames, [&](int i) { surface.Update(i, positions(i)); });
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < frames; ++i) {
    for (int n = 0; n < 20; ++n) {
      const Eigen::Vector3d x(u(rng), u(rng), u(rng));
      EXPECT_NEAR(surface.ClosestPoint(i, x)->distance,
                  BruteDistance(x, positions(i), rest.triangles), 1e-12)
          << "frame " << i;
    }
  }
}

// Independent neighbourhood: the triangles incident to j (rings = 1), or to j or any vertex
// sharing a triangle with j (rings = 2).
std::set<int> Neighbourhood(const SurfaceMesh& m, int j, int rings) {
  std::set<int> near_vertices = {j};
  if (rings == 2) {
    for (int t = 0; t < m.num_triangles(); ++t) {
      if ((m.triangles.col(t).array() == j).any()) {
        for (int k = 0; k < 3; ++k) near_vertices.insert(m.triangles(k, t));
      }
    }
  }
  std::set<int> excluded;
  for (int t = 0; t < m.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (near_vertices.count(m.triangles(k, t))) excluded.insert(t);
    }
  }
  return excluded;
}

TEST(DeformingSurface, SelfQueriesSkipExactlyTheVertexNeighbourhood) {
  std::mt19937 rng(2);
  const SurfaceMesh rest = MakeLumpySphere(20, 10, 0.5, &rng);
  for (int rings = 1; rings <= 2; ++rings) {
    DeformingSurfaceOptions options;
    options.neighbourhood_rings = rings;
    DeformingSurface surface(rest, 1, options);
    for (int j = 0; j < rest.num_vertices(); j += 7) {
      const std::set<int> excluded = Neighbourhood(rest, j, rings);
      const Eigen::Vector3d x = rest.vertices.col(j);
      const std::optional<SurfacePoint> p = surface.ClosestPoint(0, x, j);
      ASSERT_TRUE(p.has_value());
      EXPECT_EQ(excluded.count(p->triangle), 0u) << "vertex " << j;
      EXPECT_NEAR(p->distance, BruteDistance(x, rest.vertices, rest.triangles, excluded), 1e-12)
          << "vertex " << j << " rings " << rings;
      EXPECT_GT(p->distance, 0);
    }
  }
}

TEST(DeformingSurface, SelfContactCandidatesMatchBruteForce) {
  // Two spheres 0.05 apart in one surface, so that candidates come from both the other part
  // and (near the poles, where triangles are small) the vertex's own sphere.
  std::mt19937 rng(3);
  const SurfaceMesh a = MakeLumpySphere(24, 12, 0.5, &rng);
  SurfaceMesh both;
  const double gap = 0.05;
  const double shift = a.vertices.row(0).maxCoeff() - a.vertices.row(0).minCoeff() + gap;
  both.vertices.resize(3, 2 * a.num_vertices());
  both.vertices << a.vertices, (a.vertices.colwise() + Eigen::Vector3d(shift, 0, 0));
  both.triangles.resize(3, 2 * a.num_triangles());
  both.triangles << a.triangles, (a.triangles.array() + a.num_vertices()).matrix();
  DeformingSurface surface(both, 1);
  const double radius = 0.1;
  const std::vector<SelfContactCandidate> candidates = surface.FindSelfContactCandidates(0, radius);
  std::map<int, SurfacePoint> found;
  for (const SelfContactCandidate& c : candidates) found[c.vertex] = c.closest;
  int across = 0;
  for (int j = 0; j < both.num_vertices(); ++j) {
    const double d = BruteDistance(both.vertices.col(j), both.vertices, both.triangles,
                                   Neighbourhood(both, j, 2));
    ASSERT_EQ(found.count(j) == 1, d <= radius) << "vertex " << j << " d " << d;
    if (d > radius) continue;
    EXPECT_NEAR(found[j].distance, d, 1e-12);
    const bool first = j < a.num_vertices();
    if (first != (found[j].triangle < a.num_triangles())) {
      ++across;
      EXPECT_GT(found[j].signed_distance, 0);  // In front of the other sphere's faces.
    }
  }
  EXPECT_GT(across, 2);  // Some vertices see the other sphere across the gap.
}

TEST(DeformingSurfaceOptions, RejectsZeroRings) {
  DeformingSurfaceOptions options;
  options.neighbourhood_rings = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("neighbourhood_rings"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
