#include "residuals/eom_residual.h"

#include <random>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "test/testing/cost_function_checker.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

using testing_util::ExpectJacobiansMatchFiniteDifferences;
using testing_util::RandomVector;

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

struct Fixture {
  std::unique_ptr<LinearModalModel> model = testing_util::MakeSmallLinearModel(kGravity);
  EomWeights weights;

  Fixture() {
    const int v = model->num_vertices();
    weights.kinetic_vertices = testing_util::AllVertices(*model);
    weights.kinetic_weights = Eigen::VectorXd::Ones(v);
    weights.eom = 2.0;
    weights.dmp = 0.5;
    weights.force_scale = 1.0;
  }

  EomFrameData Frame(const Eigen::Matrix3Xd& forces, std::vector<int> vertices) const {
    EomFrameData frame;
    frame.time_step = 0.05;
    frame.dmp_target = Eigen::Vector3d(0.3, -0.2, 0.1);
    frame.contact_vertices = std::move(vertices);
    frame.contact_forces = forces;
    return frame;
  }

  Eigen::VectorXd Pose(const Eigen::Vector3d& c, const Eigen::Vector3d& w) const {
    return testing_util::RigidPose(*model, c, w);
  }
};

TEST(EomResidual, JacobiansMatchFiniteDifferences) {
  const Fixture f;
  std::mt19937 rng(11);
  const Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Random(3, 2) * 5.0;
  for (bool first_frame : {false, true}) {
    EomResidual residual(*f.model, f.weights, f.Frame(forces, {1, 4}), first_frame);
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<Eigen::VectorXd> blocks;
      for (int b = 0; b < (first_frame ? 2 : 3); ++b)
        blocks.push_back(RandomVector(f.model->dof(), 0.5, &rng));
      ExpectJacobiansMatchFiniteDifferences(residual, blocks, 1e-6);
    }
  }
}

// Falling from rest with no forces, c_i = c_0 + g h² i(i+1)/2 solves the discrete equations
// exactly (p_{−1} = p_0), so C_EOM is zero on every frame; any other step is not.
TEST(EomResidual, FreeFallFromRestHasZeroResidual) {
  const Fixture f;
  const double h = 0.05;
  const Eigen::Vector3d c0(0.1, 0.2, 1.0), w(0.3, -0.4, 0.2);
  auto frame_at = [&](int i) { return f.Pose(c0 + kGravity * h * h * i * (i + 1) / 2.0, w); };
  Eigen::VectorXd residual(f.model->dof());
  EomFrameData data = f.Frame(Eigen::Matrix3Xd(3, 0), {});
  data.dmp_target.setZero();
  {
    EomResidual first(*f.model, f.weights, data, /*first_frame=*/true);
    const Eigen::VectorXd p1 = frame_at(1), p0 = frame_at(0);
    const double* blocks[] = {p1.data(), p0.data()};
    ASSERT_TRUE(first.Evaluate(blocks, residual.data(), nullptr));
    EXPECT_LT(residual.norm(), 1e-9) << residual.transpose();
  }
  EomResidual step(*f.model, f.weights, data, /*first_frame=*/false);
  for (int i = 1; i < 6; ++i) {
    const Eigen::VectorXd next = frame_at(i + 1), now = frame_at(i), before = frame_at(i - 1);
    const double* blocks[] = {next.data(), now.data(), before.data()};
    ASSERT_TRUE(step.Evaluate(blocks, residual.data(), nullptr));
    EXPECT_LT(residual.norm(), 1e-9) << "frame " << i << ": " << residual.transpose();
  }
  // Half the fall is a violation of M a = M g: a residual of about m g on the vertical.
  const Eigen::VectorXd next = f.Pose(c0 + kGravity * h * h * 0.5, w), now = frame_at(0);
  const double* blocks[] = {next.data(), now.data()};
  EomResidual first(*f.model, f.weights, data, /*first_frame=*/true);
  ASSERT_TRUE(first.Evaluate(blocks, residual.data(), nullptr));
  EXPECT_NEAR(residual[f.model->layout().c() + 2] / std::sqrt(f.weights.eom),
              0.5 * f.model->total_mass() * 9.81, 1e-9);
}

// At rest on the ground (bottom corners), the rigid block vanishes exactly when the contact
// forces carry the weight with no net torque; 90 % of the weight leaves 10 % unbalanced.
TEST(EomResidual, RestingContactBalancesTheWeightOnlyWithTheRightForces) {
  const Fixture f;
  // Bottom (z = 0) vertices of the 3 × 2 × 2-vertex grid: indices k = 0 layer.
  const std::vector<int> bottom = {0, 1, 2, 3, 4, 5};
  const Eigen::VectorXd& m = f.model->vertex_masses();
  const Eigen::VectorXd p = f.Pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d::Zero());
  VertexEvaluation rest;
  f.model->EvaluateVertices(p, bottom, Derivatives::kNone, &rest);
  // Forces at the bottom vertices whose resultant is M g up and whose moment about c is zero:
  // least-norm vertical forces solving [1ᵀ; x; y] f_z = [M g, M g c_x, M g c_y].
  Eigen::MatrixXd a(3, bottom.size());
  a.row(0).setOnes();
  a.row(1) = rest.positions.row(0);
  a.row(2) = rest.positions.row(1);
  const double weight = m.sum() * 9.81;
  const Eigen::VectorXd fz = a.transpose() * (a * a.transpose()).ldlt().solve(
                                                 Eigen::Vector3d(weight, weight * p[f.model->layout().c()],
                                                                 weight * p[f.model->layout().c() + 1]));
  for (double share : {1.0, 0.9}) {
    Eigen::Matrix3Xd forces = Eigen::Matrix3Xd::Zero(3, bottom.size());
    forces.row(2) = share * fz.transpose();
    EomResidual residual(*f.model, f.weights, f.Frame(forces, bottom), /*first_frame=*/false);
    Eigen::VectorXd r(f.model->dof());
    const double* blocks[] = {p.data(), p.data(), p.data()};
    ASSERT_TRUE(residual.Evaluate(blocks, r.data(), nullptr));
    const Eigen::VectorXd rigid = r.tail(6) / std::sqrt(f.weights.eom);
    if (share == 1.0) {
      EXPECT_LT(rigid.norm(), 1e-9 * weight) << rigid.transpose();
    } else {
      EXPECT_NEAR(rigid[2], 0.1 * weight, 1e-9 * weight);
    }
  }
}

TEST(EomResidual, ForceAddsBackTheControlTerm) {
  const Fixture f;
  EomResidual residual(*f.model, f.weights, f.Frame(Eigen::Matrix3Xd(3, 0), {}), false);
  std::mt19937 rng(5);
  std::vector<Eigen::VectorXd> p;
  for (int b = 0; b < 3; ++b) p.push_back(RandomVector(f.model->dof(), 0.3, &rng));
  const double* blocks[] = {p[0].data(), p[1].data(), p[2].data()};
  Eigen::VectorXd r(f.model->dof());
  ASSERT_TRUE(residual.Evaluate(blocks, r.data(), nullptr));
  const Eigen::VectorXd g = residual.Force(blocks);
  const double s_u = std::sqrt(2.0 * 0.5 / 2.5);
  EXPECT_NEAR((s_u * (g.head(3) - Eigen::Vector3d(0.3, -0.2, 0.1)) - r.head(3)).norm(), 0, 1e-12);
  EXPECT_NEAR((std::sqrt(2.0) * g.tail(6) - r.tail(6)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace deformplan
