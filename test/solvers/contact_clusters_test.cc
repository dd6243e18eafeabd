#include "solvers/contact_clusters.h"

#include <gtest/gtest.h>

#include "solvers/plan_metrics.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

// The tiny box's four bottom corners (candidate indices; candidates are all vertices) and a
// contact pattern to load them with: a force of twice the loaded threshold where `pattern`
// says so, and a force below the threshold on every other bottom corner in the contact set.
class ContactClustersTest : public testing::Test {
 protected:
  ContactClustersTest() {
    const Eigen::Matrix3Xd& rest = box_.model->centred_rest();
    const double bottom = rest.row(2).minCoeff(), left = rest.row(0).minCoeff(),
                 right = rest.row(0).maxCoeff();
    for (int j = 0; j < rest.cols(); ++j)
      if (rest(2, j) == bottom && (rest(0, j) == left || rest(0, j) == right)) corners_.push_back(j);
  }

  // pattern[i][k]: corner k loaded in frame i.
  PlanState StateFor(const std::vector<std::vector<bool>>& pattern) const {
    const PlanProblem& plan = box_.plan;
    const double loaded = LoadedForceThreshold(plan);
    PlanState state;
    state.forces.assign(plan.num_frames, Eigen::Matrix3Xd::Zero(3, plan.contact_candidates.size()));
    state.contacts.resize(plan.num_frames);
    for (int i = 0; i < plan.num_frames; ++i)
      for (size_t k = 0; k < corners_.size(); ++k) {
        state.contacts[i].push_back(corners_[k]);
        state.forces[i].col(corners_[k]) = Eigen::Vector3d(0, 0, (pattern[i][k] ? 2.0 : 0.5) * loaded);
      }
    return state;
  }

  // Frames alternate between the corner pairs {0, 3} and {1, 2} every `run` frames.
  std::vector<std::vector<bool>> Trot(int run) const {
    std::vector<std::vector<bool>> pattern;
    for (int i = 0; i < box_.plan.num_frames; ++i) {
      const bool first = (i / run) % 2 == 0;
      pattern.push_back({first, !first, !first, first});
    }
    return pattern;
  }

  testing_util::TinyContactPlan box_;
  std::vector<int> corners_;  // Ascending vertex (= candidate) indices.
};

TEST_F(ContactClustersTest, FindsTheCornersOfTheBox) { ASSERT_EQ(corners_.size(), 4u); }

TEST_F(ContactClustersTest, ATrotCyclesWithEveryCornerLoadedHalfTheTime) {
  // 12 frames, runs of 3: each pair is loaded in 6 frames and steps once.
  const ContactClusterMetrics metrics = ComputeContactClusters(box_.plan, StateFor(Trot(3)));
  ASSERT_EQ(metrics.clusters.size(), 4u);  // The corners are 0.2 m or more apart; link 0.049 m.
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(metrics.clusters[k].candidates, std::vector<int>{corners_[k]});
    EXPECT_DOUBLE_EQ(metrics.clusters[k].loaded_fraction, 0.5);
    EXPECT_EQ(metrics.clusters[k].steps, 1);
    const Eigen::Vector3d rest =
        box_.model->centred_rest().col(corners_[k]) + box_.plan.initial.segment<3>(box_.model->layout().c());
    EXPECT_NEAR((metrics.clusters[k].rest_centroid - rest).norm(), 0, 1e-12);
  }
  EXPECT_TRUE(metrics.cycles);
}

TEST_F(ContactClustersTest, AHopDoesNotCycle) {
  // Every corner loaded in frames 0–3 and 8–11, none in 4–7: each steps once, but they never
  // alternate.
  std::vector<std::vector<bool>> pattern;
  for (int i = 0; i < box_.plan.num_frames; ++i) pattern.push_back(std::vector<bool>(4, i < 4 || i >= 8));
  const ContactClusterMetrics metrics = ComputeContactClusters(box_.plan, StateFor(pattern));
  ASSERT_EQ(metrics.clusters.size(), 4u);
  for (const ContactCluster& cluster : metrics.clusters) {
    EXPECT_DOUBLE_EQ(cluster.loaded_fraction, 8.0 / 12.0);
    EXPECT_EQ(cluster.steps, 1);
  }
  EXPECT_FALSE(metrics.cycles);
}

TEST_F(ContactClustersTest, StandingOrLiftingOnceIsNoStep) {
  // Corners 0 and 3 stand throughout, 1 and 2 lift off at frame 6 and stay up.
  std::vector<std::vector<bool>> pattern;
  for (int i = 0; i < box_.plan.num_frames; ++i) pattern.push_back({true, i < 6, i < 6, true});
  const ContactClusterMetrics metrics = ComputeContactClusters(box_.plan, StateFor(pattern));
  ASSERT_EQ(metrics.clusters.size(), 4u);
  EXPECT_DOUBLE_EQ(metrics.clusters[0].loaded_fraction, 1.0);
  EXPECT_DOUBLE_EQ(metrics.clusters[1].loaded_fraction, 0.5);
  for (const ContactCluster& cluster : metrics.clusters) EXPECT_EQ(cluster.steps, 0);
  EXPECT_FALSE(metrics.cycles);
}

TEST_F(ContactClustersTest, LinksCandidatesCloserThanTheShareOfTheBodySize) {
  // Link 0.25 m: the corners at one end (0.2 m apart) join, the ends (0.4 m apart) do not. The
  // trot then loads each end's cluster in every frame: no step, no cycle.
  box_.plan.body_size = 0.25 / kClusterLinkShare;
  const ContactClusterMetrics metrics = ComputeContactClusters(box_.plan, StateFor(Trot(3)));
  ASSERT_EQ(metrics.clusters.size(), 2u);
  for (const ContactCluster& cluster : metrics.clusters) {
    EXPECT_EQ(cluster.candidates.size(), 2u);
    EXPECT_DOUBLE_EQ(cluster.loaded_fraction, 1.0);
    EXPECT_EQ(cluster.steps, 0);
  }
  EXPECT_FALSE(metrics.cycles);
}

TEST_F(ContactClustersTest, ForcesBelowTheThresholdMakeNoCluster) {
  const std::vector<std::vector<bool>> none(box_.plan.num_frames, std::vector<bool>(4, false));
  EXPECT_TRUE(ComputeContactClusters(box_.plan, StateFor(none)).clusters.empty());
  EXPECT_TRUE(ComputeContactClusters(box_.plan, PlanState()).clusters.empty());
}

}  // namespace
}  // namespace deformplan
