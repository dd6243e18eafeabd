#include "core/world/contact_set.h"

#include <gtest/gtest.h>

namespace deformplan {
namespace {

// Ground z = 0, ε1 = 0.1, ε2 = 0.1; four vertices in two frames, heights chosen per case.
class ContactSetTest : public ::testing::Test {
 protected:
  ContactSetTest() : env_(Environment::Create(GroundPlane{}, {}).value()) {
    options_.distance_threshold = 0.1;
    options_.force_ratio = 0.1;
  }
  static Eigen::Matrix3Xd AtHeights(const Eigen::Vector4d& z) {
    Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 4);
    x.row(2) = z.transpose();
    return x;
  }
  Environment env_;
  ContactSetOptions options_;
};

TEST_F(ContactSetTest, AddsNearVerticesAndRemovesFarUnloadedOnes) {
  ContactSet set(2, 4, options_);
  const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, 4);
  // Frame 0: v0 near, v3 penetrating; frame 1: only v2 near (exactly at ε1).
  ContactSetChange change =
      set.Update(env_, {AtHeights({0.05, 0.5, 0.5, -0.2}), AtHeights({0.5, 0.5, 0.1, 0.5})},
                 {zero, zero});
  EXPECT_EQ(change.added, 3);
  EXPECT_EQ(change.removed, 0);
  EXPECT_EQ(set.env_members(0), (std::vector<int>{0, 3}));
  EXPECT_EQ(set.env_members(1), (std::vector<int>{2}));

  // Everything lifts off; frame 0's v3 carries the largest force (10 N), v0 carries 0.5 N
  // (< ε2 · 10), frame 1's v2 carries 2 N (≥ ε2 · 10) and v1 of frame 0 comes down to 0.02.
  Eigen::Matrix3Xd f0 = zero, f1 = zero;
  f0.col(0) = Eigen::Vector3d(0, 0, 0.5);
  f0.col(3) = Eigen::Vector3d(0, 6, 8);
  f1.col(2) = Eigen::Vector3d(2, 0, 0);
  change = set.Update(env_, {AtHeights({0.5, 0.02, 0.5, 0.5}), AtHeights({0.5, 0.5, 0.5, 0.5})},
                      {f0, f1});
  EXPECT_EQ(set.env_members(0), (std::vector<int>{1, 3}));  // v0 left, v3 kept by its load.
  EXPECT_EQ(set.env_members(1), (std::vector<int>{2}));     // kept: 2 N ≥ 1 N.
  EXPECT_EQ(change.added, 1);
  EXPECT_EQ(change.removed, 1);
  EXPECT_TRUE(set.InEnv(0, 3));
  EXPECT_FALSE(set.InEnv(0, 0));
  // C_SHUFFLE follows C_ENV.
  for (int i = 0; i < 2; ++i) EXPECT_EQ(set.shuffle_members(i), set.env_members(i));
}

TEST_F(ContactSetTest, NearVerticesStayWhateverTheirForce) {
  ContactSet set(1, 4, options_);
  const Eigen::Matrix3Xd zero = Eigen::Matrix3Xd::Zero(3, 4);
  set.Update(env_, {AtHeights({0.0, 0.0, 0.5, 0.5})}, {zero});
  Eigen::Matrix3Xd f = zero;
  f.col(0) = Eigen::Vector3d(0, 0, 100);
  const ContactSetChange change = set.Update(env_, {AtHeights({0.0, 0.09, 0.5, 0.5})}, {f});
  EXPECT_EQ(change.removed, 0);
  EXPECT_EQ(set.env_members(0), (std::vector<int>{0, 1}));
}

TEST(ContactSetOptions, ValidatesThresholds) {
  std::string why;
  const ContactSetOptions valid{0.01, 0.01};
  EXPECT_TRUE(valid.IsValid(&why));
  ContactSetOptions options = valid;
  options.distance_threshold = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("distance_threshold"), std::string::npos);
  EXPECT_FALSE(ContactSetOptions().IsValid(&why)) << "unset fields must not pass";
  options = valid;
  options.force_ratio = 1.5;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("force_ratio"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
