#include "core/world/ground_placement.h"

#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

Eigen::Matrix3Xd Positions(const ReducedModel& model, const Eigen::VectorXd& p) {
  std::vector<int> all(model.num_vertices());
  std::iota(all.begin(), all.end(), 0);
  VertexEvaluation out;
  model.EvaluateVertices(p, all, Derivatives::kNone, &out);
  return out.positions;
}

TEST(RestOnGround, LowestVertexSitsTheGapAboveATiltedGround) {
  const auto model = testing_util::MakeSmallLinearModel();
  Eigen::VectorXd p = testing_util::RigidPose(*model, Eigen::Vector3d(0.3, -0.2, 5.0),
                                              Eigen::Vector3d(0.4, -0.3, 1.1));
  p.head(model->num_modes()) << 0.02, -0.01, 0.03;  // deformed, so no symmetry helps
  GroundPlane ground;
  ground.normal = Eigen::Vector3d(0.2, -0.1, 2.0);  // not unit length
  ground.height = 0.7;
  const double gap = 0.004;
  const Eigen::VectorXd placed = RestOnGround(*model, p, ground, gap);

  const Eigen::Vector3d n = ground.normal.normalized();
  const double plane = ground.height / ground.normal.norm();
  const Eigen::RowVectorXd heights = n.transpose() * Positions(*model, placed);
  EXPECT_NEAR(heights.minCoeff() - plane, gap, 1e-12);
  // Only the translation along n changed.
  const FrameLayout layout = model->layout();
  EXPECT_EQ(placed.head(model->num_modes()), p.head(model->num_modes()));
  EXPECT_EQ(placed.segment<3>(layout.w()), p.segment<3>(layout.w()));
  const Eigen::Vector3d moved = placed.segment<3>(layout.c()) - p.segment<3>(layout.c());
  EXPECT_NEAR(moved.cross(n).norm(), 0, 1e-12);
  EXPECT_LT(moved.dot(n), 0);  // it started 5 m up
}

TEST(RestOnGround, LiftsABodyThatStartsBelowTheGround) {
  const auto model = testing_util::MakeSmallLinearModel();
  const Eigen::VectorXd p =
      testing_util::RigidPose(*model, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::Zero());
  const Eigen::VectorXd placed = RestOnGround(*model, p, GroundPlane(), 0.0);
  EXPECT_NEAR(Positions(*model, placed).row(2).minCoeff(), 0.0, 1e-12);
}

}  // namespace
}  // namespace deformplan
