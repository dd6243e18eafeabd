#include "core/world/self_contact_set.h"

#include <set>

#include <gtest/gtest.h>

#include "test/testing/test_meshes.h"
#include "test/testing/folding_strip.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

using testing_meshes::BruteTriangleSquaredDistance;

constexpr double kGap = 0.01;
constexpr double kRadius = 0.04;

// Frames 0..3 at deformations (0, u_1, u_2, u_3).
Eigen::MatrixXd Frames(const ReducedModel& model, const std::vector<double>& u) {
  Eigen::MatrixXd frames = Eigen::MatrixXd::Zero(model.dof(), 1 + u.size());
  for (size_t i = 0; i < u.size(); ++i) frames(0, i + 1) = u[i];
  return frames;
}

// The closest distance from surface vertex j to the triangles outside its 2-ring
// neighbourhood (triangles touching j or an edge neighbour of j), by brute force.
double BruteSelfDistance(int j, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& triangles) {
  std::set<int> near = {j};
  for (int t = 0; t < triangles.cols(); ++t)
    for (int k = 0; k < 3; ++k)
      if (triangles(k, t) == j) near.insert({triangles(0, t), triangles(1, t), triangles(2, t)});
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < triangles.cols(); ++t) {
    if (near.count(triangles(0, t)) || near.count(triangles(1, t)) || near.count(triangles(2, t)))
      continue;
    best = std::min(best, BruteTriangleSquaredDistance(x.col(j), x.col(triangles(0, t)),
                                                       x.col(triangles(1, t)),
                                                       x.col(triangles(2, t))));
  }
  return std::sqrt(best);
}

TEST(SelfContactSet, FoldedFramesMatchBruteForceInModelNumbering) {
  const testing_util::FoldingStrip strip = testing_util::MakeFoldingStrip(kGap);
  const ReducedModel& model = *strip.model;
  SelfContactSetOptions options;
  options.search_radius = kRadius;
  SelfContactSet set(model, strip.surface, 3, options);
  // Frames in parallel, each its own shape: folded, nearly folded, at rest. (Not u = 0.5:
  // there the mode collapses the turned half onto a line of degenerate triangles.)
  const Eigen::MatrixXd frames = Frames(model, {1.0, 0.9, 0.0});
  const int total = set.Update(frames);
  EXPECT_TRUE(set.all_pairs()[0].empty());
  EXPECT_GT(set.pairs(1).size(), 0u);
  EXPECT_TRUE(set.pairs(3).empty());

  const std::set<int> surface(strip.surface.data(), strip.surface.data() + strip.surface.size());
  ASSERT_LT(surface.size(), static_cast<size_t>(model.num_vertices()));  // Has interior vertices.
  int counted = 0;
  for (int i = 1; i <= 3; ++i) {
    VertexEvaluation eval;
    model.EvaluateVertices(frames.col(i), testing_util::AllVertices(model), Derivatives::kNone,
                           &eval);
    const Eigen::Matrix3Xd& x = eval.positions;
    std::map<int, const SelfContactPair*> by_vertex;
    for (const SelfContactPair& pair : set.pairs(i)) by_vertex[pair.vertex] = &pair;
    for (int j = 0; j < model.num_vertices(); ++j) {
      const double brute = surface.count(j) ? BruteSelfDistance(j, x, strip.surface)
                                            : std::numeric_limits<double>::infinity();
      const auto found = by_vertex.find(j);
      ASSERT_EQ(found != by_vertex.end(), brute <= kRadius) << "frame " << i << " vertex " << j;
      if (found == by_vertex.end()) continue;
      const SelfContactPair& pair = *found->second;
      EXPECT_NEAR(pair.distance, brute, 1e-12);
      // The corners are a boundary triangle in model numbering, and the pair's point is at
      // the reported distance.
      bool is_triangle = false;
      for (int t = 0; t < strip.surface.cols(); ++t)
        is_triangle |= strip.surface.col(t) == pair.corners;
      EXPECT_TRUE(is_triangle) << pair.corners.transpose();
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) point += pair.barycentric[k] * x.col(pair.corners[k]);
      EXPECT_NEAR((x.col(j) - point).norm(), pair.distance, 1e-12);
      ++counted;
    }
  }
  EXPECT_EQ(counted, total);
}

TEST(SelfContactSet, RefitsToEachNewTrajectory) {
  const testing_util::FoldingStrip strip = testing_util::MakeFoldingStrip(kGap);
  SelfContactSetOptions options;
  options.search_radius = kRadius;
  SelfContactSet set(*strip.model, strip.surface, 2, options);
  const int folded = set.Update(Frames(*strip.model, {1.0, 1.0}));
  ASSERT_GT(folded, 0);
  const std::vector<SelfContactPair> first = set.pairs(2);
  EXPECT_EQ(set.Update(Frames(*strip.model, {0.0, 0.0})), 0);
  EXPECT_EQ(set.Update(Frames(*strip.model, {1.0, 1.0})), folded);
  ASSERT_EQ(set.pairs(2).size(), first.size());
  for (size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(set.pairs(2)[k].vertex, first[k].vertex);
    EXPECT_EQ(set.pairs(2)[k].corners, first[k].corners);
    EXPECT_EQ(set.pairs(2)[k].distance, first[k].distance);
  }
}

TEST(SelfContactSetOptions, RejectsBadValues) {
  std::string why;
  SelfContactSetOptions options;
  EXPECT_TRUE(options.IsValid(&why));
  options.search_radius = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("search_radius"), std::string::npos);
  options = {};
  options.neighbourhood_rings = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("neighbourhood_rings"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
