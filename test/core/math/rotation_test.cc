#include "core/math/rotation.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "test/testing/reduced_model_checker.h"

namespace deformplan {
namespace {

// Rotation vectors spanning the series region, both sides of its limit |w| = 1, near π and
// beyond 2π (as a rolling body's unwrapped rotation reaches).
std::vector<Eigen::Vector3d> SampleRotationVectors() {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  std::vector<Eigen::Vector3d> samples = {Eigen::Vector3d::Zero()};
  for (double angle : {1e-9, 1e-4, 0.3, 1.0 - 1e-7, 1.0 + 1e-7, 2.0, M_PI - 1e-6, 4.0, 7.5})
    samples.push_back(angle * axis);
  samples.push_back(Eigen::Vector3d(1.2, 0.0, -0.4));
  return samples;
}

Eigen::VectorXd Flatten(const Eigen::Matrix3d& m) {
  return Eigen::Map<const Eigen::VectorXd>(m.data(), 9);
}

TEST(Rotation, MatchesAngleAxisAndIsOrthonormal) {
  for (const Eigen::Vector3d& w : SampleRotationVectors()) {
    const Eigen::Matrix3d r = RotationFromVector(w);
    const double angle = w.norm();
    const Eigen::Matrix3d expected =
        angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    EXPECT_LT((r - expected).cwiseAbs().maxCoeff(), 1e-14) << "w = " << w.transpose();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(Rotation, FirstAndSecondDerivativesMatchCentralDifferences) {
  testing::DerivativeCheckOptions options;
  options.step = 1e-6;
  for (const Eigen::Vector3d& w : SampleRotationVectors()) {
    RotationJet jet;
    EvaluateRotation(w, 2, &jet);
    Eigen::MatrixXd first(9, 3), second(27, 3);
    for (int k = 0; k < 3; ++k) {
      first.col(k) = Flatten(jet.first[k]);
      for (int l = 0; l < 3; ++l) second.block(9 * l, k, 9, 1) = Flatten(jet.second[l][k]);
    }
    const auto rotation = [](const Eigen::VectorXd& v) {
      return Flatten(RotationFromVector(v));
    };
    const auto derivative = [](const Eigen::VectorXd& v) {
      RotationJet j;
      EvaluateRotation(v, 1, &j);
      Eigen::VectorXd out(27);
      for (int l = 0; l < 3; ++l) out.segment(9 * l, 9) = Flatten(j.first[l]);
      return out;
    };
    EXPECT_TRUE(testing::CheckJacobian(rotation, first, w, options, "∂R/∂w"))
        << "w = " << w.transpose();
    EXPECT_TRUE(testing::CheckJacobian(derivative, second, w, options, "∂²R/∂w²"))
        << "w = " << w.transpose();
  }
}

TEST(Rotation, DerivativesAtTheIdentityAreTheGenerators) {
  RotationJet jet;
  EvaluateRotation(Eigen::Vector3d::Zero(), 2, &jet);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d e = Skew(Eigen::Vector3d::Unit(k));
    EXPECT_LT((jet.first[k] - e).cwiseAbs().maxCoeff(), 1e-15);
    for (int l = 0; l < 3; ++l) {
      const Eigen::Matrix3d el = Skew(Eigen::Vector3d::Unit(l));
      // exp(K) = I + K + K²/2 + …: ∂²/∂w_k∂w_l = (E_k E_l + E_l E_k) / 2.
      EXPECT_LT((jet.second[k][l] - 0.5 * (e * el + el * e)).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(Rotation, SeriesAndClosedFormAgreeAtTheirSwitch) {
  // Just below |w| = 1 the series is used, just above the closed forms; a first-order step
  // across the switch must land on the other side's values.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2) / 3.0;
  const Eigen::Vector3d below_w = (1.0 - 1e-10) * axis, step = 2e-10 * axis;
  RotationJet below, above;
  EvaluateRotation(below_w, 2, &below);
  EvaluateRotation(below_w + step, 2, &above);
  Eigen::Matrix3d rotation = below.rotation;
  for (int l = 0; l < 3; ++l) rotation += step[l] * below.first[l];
  EXPECT_LT((rotation - above.rotation).cwiseAbs().maxCoeff(), 1e-15);
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix3d first = below.first[k];
    for (int l = 0; l < 3; ++l) first += step[l] * below.second[k][l];
    EXPECT_LT((first - above.first[k]).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(Rotation, LogMapInvertsTheExpMapUpToPi) {
  for (const Eigen::Vector3d& w : SampleRotationVectors()) {
    const Eigen::Vector3d log = RotationVectorFromMatrix(RotationFromVector(w));
    EXPECT_LE(log.norm(), M_PI + 1e-12);
    EXPECT_LT((RotationFromVector(log) - RotationFromVector(w)).cwiseAbs().maxCoeff(), 1e-12);
    if (w.norm() < M_PI - 1e-3) {
      EXPECT_LT((log - w).norm(), 1e-12) << "w = " << w.transpose();
    }
  }
}

TEST(Rotation, UnwrapRecoversAContinuousRollingSequence) {
  // A body rolling about a tilted axis through 6 turns; frame-wise log maps wrap to |w| ≤ π
  // (and flip the axis past π); unwrapping must give back the continuous angle.
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1.0, -0.1).normalized();
  const int frames = 130;
  Eigen::Matrix3Xd truth(3, frames), wrapped(3, frames);
  for (int i = 0; i < frames; ++i) {
    truth.col(i) = 0.3 * i * axis;
    wrapped.col(i) = RotationVectorFromMatrix(RotationFromVector(truth.col(i)));
  }
  EXPECT_GT((wrapped - truth).cwiseAbs().maxCoeff(), 1.0);  // the wrapping is real
  UnwrapRotationVectors(&wrapped);
  EXPECT_LT((wrapped - truth).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Rotation, NearestEquivalentOfTheIdentityFollowsTheReference) {
  const Eigen::Vector3d reference(0.0, 0.0, 2.0 * M_PI + 0.1);
  const Eigen::Vector3d nearest = NearestEquivalentRotationVector(Eigen::Vector3d::Zero(), reference);
  EXPECT_LT((nearest - Eigen::Vector3d(0, 0, 2.0 * M_PI)).norm(), 1e-14);
  EXPECT_LT((RotationFromVector(nearest) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
            1e-14);
}

}  // namespace
}  // namespace deformplan
