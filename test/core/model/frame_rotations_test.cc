#include "core/model/frame_rotations.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <vector>

#include "core/math/rotation.h"
#include "test/testing/reduced_model_checker.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

const Eigen::Vector3d kAxis = Eigen::Vector3d(0.3, -0.2, 1.0).normalized();

// The axial vector a of a skew matrix S = [a]×.
Eigen::Vector3d Axial(const Eigen::Matrix3d& s) {
  return 0.5 * Eigen::Vector3d(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1));
}

// Singular values (descending) of the angular Jacobian: column k = axial(∂R/∂w_k Rᵀ), the
// world-frame angular change per unit change of w_k, from the analytic derivatives.
Eigen::Vector3d AngularJacobianSingularValues(const Eigen::Vector3d& w) {
  RotationJet jet;
  EvaluateRotation(w, 1, &jet);
  Eigen::Matrix3d j;
  for (int k = 0; k < 3; ++k) j.col(k) = Axial(jet.first[k] * jet.rotation.transpose());
  return Eigen::JacobiSVD<Eigen::Matrix3d>(j).singularValues();
}

TEST(FrameRotations, ExpMapJacobianLosesRankAtFullTurnsAsItsClosedFormSays) {
  for (const double theta :
       {0.5, M_PI, 2 * M_PI - 1e-3, 2 * M_PI, 2 * M_PI + 0.3, 4 * M_PI - 1e-2, 6 * M_PI}) {
    const Eigen::Vector3d sigma = AngularJacobianSingularValues(theta * kAxis);
    // Closed form: 1 along ŵ, 2|sin(θ/2)|/θ ≤ 1 twice across it.
    const double across = 2.0 * std::abs(std::sin(0.5 * theta)) / theta;
    const Eigen::Vector3d expected(1, across, across);
    EXPECT_LT((sigma - expected).cwiseAbs().maxCoeff(), 1e-12) << "θ = " << theta;
  }
  // Exactly at one turn a step across ŵ does not rotate the body at all.
  EXPECT_LT(AngularJacobianSingularValues(2 * M_PI * kAxis)(2), 1e-12);
}

TEST(FrameRotations, ModelDerivativesStayCorrectNearFullTurns) {
  const auto model = testing_util::MakeSmallLinearModel();
  Eigen::VectorXd p = testing::RandomConfiguration(*model, 7, 0.05, 0.3, 0.0);
  for (const double theta : {2 * M_PI - 1e-3, 2 * M_PI, 2 * M_PI + 1e-3, 4 * M_PI + 0.2}) {
    p.segment<3>(model->layout().w()) = theta * kAxis + Eigen::Vector3d(1e-4, 0, -2e-4);
    EXPECT_TRUE(testing::CheckReducedModelDerivatives(*model, p, testing_util::AllVertices(*model)))
        << "θ = " << theta;
  }
}

// A body rolling 6 turns about kAxis (with a small wobble across it), w continuous.
Eigen::MatrixXd RollingFrames(const FrameLayout& layout) {
  const int frames = 150;
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(layout.dof(), frames);
  for (int i = 0; i < frames; ++i) {
    p.col(i)(0) = 0.01 * std::sin(0.1 * i);  // Some deformation.
    p.col(i).segment<3>(layout.c()) << 0.05 * i, 0, 0.2;
    p.col(i).segment<3>(layout.w()) =
        0.25 * i * kAxis + 0.05 * std::sin(0.3 * i) * Eigen::Vector3d::UnitX();
  }
  return p;
}

TEST(FrameRotations, ReanchoringKeepsEveryVertexAndConditionsEveryFrame) {
  const auto model = testing_util::MakeSmallLinearModel();
  const FrameLayout layout = model->layout();
  const Eigen::MatrixXd rolling = RollingFrames(layout);
  Eigen::MatrixXd anchored = rolling;
  ReanchorFrameRotations(layout, 1, &anchored);
  EXPECT_EQ(anchored.col(0), rolling.col(0));  // The initial frame is left as given.
  double worst_before = 1, worst_after = 1;
  for (int i = 1; i < rolling.cols(); ++i) {
    const Eigen::Vector3d w = anchored.col(i).segment<3>(layout.w());
    EXPECT_LE(w.norm(), M_PI + 1e-12);
    VertexEvaluation before, after;
    model->EvaluateVertices(rolling.col(i), testing_util::AllVertices(*model), Derivatives::kNone,
                            &before);
    model->EvaluateVertices(anchored.col(i), testing_util::AllVertices(*model), Derivatives::kNone,
                            &after);
    EXPECT_LT((before.positions - after.positions).cwiseAbs().maxCoeff(), 1e-12) << "frame " << i;
    worst_before = std::min(
        worst_before, AngularJacobianSingularValues(rolling.col(i).segment<3>(layout.w()))(2));
    worst_after = std::min(worst_after, AngularJacobianSingularValues(w)(2));
  }
  EXPECT_LT(worst_before, 0.05);  // The rolling trajectory passes close to full turns...
  EXPECT_GE(worst_after, 2.0 / M_PI - 1e-12);  // ...its re-anchored frames never do.
}

TEST(FrameRotations, UnwrappingRestoresTheContinuousRollingTrajectory) {
  const FrameLayout layout{2};
  const Eigen::MatrixXd rolling = RollingFrames(layout);
  Eigen::MatrixXd anchored = rolling;
  ReanchorFrameRotations(layout, 1, &anchored);
  EXPECT_GT((anchored - rolling).cwiseAbs().maxCoeff(), 1.0);  // 2π jumps inside.
  UnwrapFrameRotations(layout, &anchored);
  EXPECT_LT((anchored - rolling).cwiseAbs().maxCoeff(), 1e-9);
  for (int i = 1; i < anchored.cols(); ++i)
    EXPECT_LT((anchored.col(i) - anchored.col(i - 1)).segment<3>(layout.w()).norm(), 0.5);
}

TEST(FrameRotations, ReanchorLeavesShortVectorsAndKeepsTheRotation) {
  const Eigen::Vector3d short_w = 3.0 * kAxis;
  EXPECT_EQ(ReanchorRotationVector(short_w), short_w);
  EXPECT_EQ(ReanchorRotationVector(Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  for (const double theta : {M_PI + 1e-6, 2 * M_PI, 5.5 * M_PI, 100.0}) {
    const Eigen::Vector3d w = ReanchorRotationVector(theta * kAxis);
    EXPECT_LE(w.norm(), M_PI + 1e-12);
    EXPECT_LT((RotationFromVector(w) - RotationFromVector(theta * kAxis)).cwiseAbs().maxCoeff(),
              1e-12);
  }
}

}  // namespace
}  // namespace deformplan
