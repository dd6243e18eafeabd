#include "residuals/eom_residual.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/mesh/box_tet_mesh.h"
#include "core/world/fluid_drag.h"
#include "core/mesh/surface_patches.h"
#include "test/testing/cost_function_checker.h"
#include "test/testing/rigid_box_body.h"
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

// A kinetic cubature set: a subset of the vertices with uneven positive weights.
EomWeights CubatureWeights(const EomWeights& full, const std::vector<int>& vertices,
                           std::mt19937* rng) {
  EomWeights subset = full;
  subset.kinetic_vertices = vertices;
  subset.kinetic_weights =
      (1.5 + testing_util::RandomVector(static_cast<int>(vertices.size()), 1.0, rng).array()).matrix();
  return subset;
}

TEST(EomResidual, JacobiansMatchFiniteDifferences) {
  const Fixture f;
  std::mt19937 rng(11);
  const Eigen::Matrix3Xd forces = testing_util::RandomUniformMatrix(3, 2, 5.0, &rng);
  const EomWeights subset = CubatureWeights(f.weights, {0, 3, 7, 10}, &rng);
  for (bool first_frame : {false, true}) {
    for (const EomWeights* weights : {&f.weights, &subset}) {
      EomResidual residual(*f.model, *weights, f.Frame(forces, {1, 4}), first_frame);
      for (int trial = 0; trial < 3; ++trial) {
        std::vector<Eigen::VectorXd> blocks;
        for (int b = 0; b < (first_frame ? 2 : 3); ++b)
          blocks.push_back(RandomVector(f.model->dof(), 0.5, &rng));
        ExpectJacobiansMatchFiniteDifferences(residual, blocks, 1e-6);
      }
    }
  }
}

// The kinetic term of docs/method.md §2 written out naively, Σ_k w_k m_k (∂v_k/∂p)ᵀ A_k / h²
// with A_k = Δ²v_k: the form C_EOM had before its c-rows were made exact.
Eigen::VectorXd NaiveKineticForce(const ReducedModel& model, const EomWeights& weights,
                                  const std::vector<Eigen::VectorXd>& p, double h) {
  const std::vector<double> coefficients = {1.0, -2.0, 1.0};
  std::vector<VertexEvaluation> eval(3);
  for (int b = 0; b < 3; ++b)
    model.EvaluateVertices(p[b], weights.kinetic_vertices, Derivatives::kFirst, &eval[b]);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(model.dof());
  for (size_t k = 0; k < weights.kinetic_vertices.size(); ++k) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    for (int b = 0; b < 3; ++b) a += coefficients[b] * eval[b].positions.col(k);
    g += weights.kinetic_weights[k] * model.vertex_masses()[weights.kinetic_vertices[k]] *
         eval[0].jacobians[k].transpose() * a / (h * h);
  }
  return g;
}

// Momentum is exact (issue 10): a free body in vacuum (no gravity, contact, drag or control)
// whose shape and orientation follow an arbitrary trajectory while c moves uniformly gets zero
// net force on c from C_EOM, for the full vertex sum and for every cubature subset, while the
// naive subset sum leaks a force of the order of the inertial forces. For the full sum the
// exact form is the naive one (Σ_j m_j x̂_j = 0).
TEST(EomResidual, ShapeChangeAloneExertsNoNetForceForAnyKineticSet) {
  Fixture f;
  f.model = testing_util::MakeSmallLinearModel(Eigen::Vector3d::Zero());
  f.weights.kinetic_vertices = testing_util::AllVertices(*f.model);
  std::mt19937 rng(23);
  const int c0 = f.model->layout().c();
  const double h = 0.05;
  std::vector<EomWeights> sets = {f.weights};
  for (const std::vector<int>& vertices :
       std::vector<std::vector<int>>{{0}, {2, 9}, {1, 5, 6, 11}, {0, 2, 3, 4, 7, 8, 10}})
    sets.push_back(CubatureWeights(f.weights, vertices, &rng));
  EomFrameData data = f.Frame(Eigen::Matrix3Xd(3, 0), {});
  data.time_step = h;
  data.dmp_target.setZero();
  for (size_t s = 0; s < sets.size(); ++s) {
    const EomResidual residual(*f.model, sets[s], data, /*first_frame=*/false);
    double largest_leak = 0;
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<Eigen::VectorXd> p;
      const Eigen::Vector3d c = testing_util::RandomVector(3, 1.0, &rng);
      const Eigen::Vector3d velocity = testing_util::RandomVector(3, 0.02, &rng);
      for (int b = 0; b < 3; ++b) {
        p.push_back(testing_util::RandomVector(f.model->dof(), 0.5, &rng));
        p.back().segment<3>(c0) = c - b * velocity;  // [p_{i+1}, p_i, p_{i−1}]: Δ²c = 0.
      }
      const double* blocks[] = {p[0].data(), p[1].data(), p[2].data()};
      const Eigen::VectorXd g = residual.Force(blocks);
      const Eigen::VectorXd naive = NaiveKineticForce(*f.model, sets[s], p, h);
      // The scale of the inertial forces in play: the u- and w-rows of the kinetic term.
      const double inertial = naive.norm();
      ASSERT_GT(inertial, 1.0);
      EXPECT_LT(g.segment<3>(c0).norm(), 1e-12 * inertial) << "set " << s << " trial " << trial;
      largest_leak = std::max(largest_leak, naive.segment<3>(c0).norm() / inertial);
      if (s == 0) {  // The full sum: elastic force aside, the same g as the naive form.
        Eigen::VectorXd gradient;
        f.model->Potential(p[0], &gradient, nullptr);
        EXPECT_LT((g - gradient - naive).norm(), 1e-10 * inertial) << "trial " << trial;
      }
    }
    if (s > 0) {
      EXPECT_GT(largest_leak, 1e-3) << "set " << s << ": the naive sum did not leak";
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

// Swimming: fluid drag as the external force, with contact forces as well, so that both force
// paths of the residual are checked together.
TEST(EomResidual, WithDragJacobiansMatchFiniteDifferences) {
  const Fixture f;
  const auto patches = ExtractSurfacePatches(MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2}));
  ASSERT_TRUE(patches.ok());
  FluidDragOptions options;
  options.fluid_velocity = Eigen::Vector3d(-0.2, 0.1, 0.3);
  options.smoothing_velocity = 0.05;
  const auto drag =
      FluidDrag::Create(*f.model, patches.value().triangles,
                        Eigen::VectorXd::Ones(patches.value().num_patches()), options, 0.05);
  ASSERT_TRUE(drag.ok()) << drag.status().message();
  std::mt19937 rng(13);
  const Eigen::Matrix3Xd forces = testing_util::RandomUniformMatrix(3, 2, 5.0, &rng);
  for (bool first_frame : {false, true}) {
    EomFrameData frame = f.Frame(forces, {2, 7});
    frame.external_force = &drag.value();
    EomResidual residual(*f.model, f.weights, frame, first_frame);
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<Eigen::VectorXd> blocks = {RandomVector(f.model->dof(), 0.5, &rng)};
      for (int b = 1; b < (first_frame ? 2 : 3); ++b)
        blocks.push_back(blocks[b - 1] + RandomVector(f.model->dof(), 0.05, &rng));
      ExpectJacobiansMatchFiniteDifferences(residual, blocks, 1e-6);
    }
  }
}

// A rigid 0.2 × 0.2 × 0.05 m box of 1 kg falling face-first from rest through water: solving
// C_EOM's residual for p_{i+1} by Newton at every step (a forward simulation with drag), its
// speed approaches v_t = sqrt(m g / (ρ A)), A = 0.04 m² the leading face, where drag balances
// the weight. It also keeps falling straight: no torque, no sideways drift.
TEST(EomResidual, BoxFallingThroughWaterReachesTerminalVelocity) {
  const double mass = 1.0, g = 9.81, h = 0.01;
  const testing_util::RigidBoxBody box = testing_util::MakeRigidBoxBody(
      {2, 2, 1}, {0.2, 0.2, 0.05}, mass, Eigen::Vector3d(0, 0, -g));
  const ReducedModel& model = *box.model;
  const FluidDragOptions options;  // Still water, ρ = 1000 kg/m³.
  const auto drag = FluidDrag::Create(model, box.patches.triangles,
                                      Eigen::VectorXd::Ones(box.patches.num_patches()), options, h);
  ASSERT_TRUE(drag.ok()) << drag.status().message();
  EomWeights weights;
  weights.kinetic_vertices = testing_util::AllVertices(model);
  weights.kinetic_weights = Eigen::VectorXd::Ones(model.num_vertices());
  EomFrameData frame;
  frame.time_step = h;
  frame.dmp_target = Eigen::VectorXd(0);
  frame.external_force = &drag.value();
  const EomResidual first(model, weights, frame, /*first_frame=*/true);
  const EomResidual step(model, weights, frame, /*first_frame=*/false);

  const int c = model.layout().c();
  std::vector<Eigen::VectorXd> p = {
      testing_util::RigidPose(model, Eigen::Vector3d(0, 0, 5), Eigen::Vector3d::Zero())};
  const int num_steps = 100;  // 1 s, twenty times the time scale v_t / g of the approach.
  for (int i = 0; i < num_steps; ++i) {
    const bool is_first = i == 0;
    const EomResidual& residual = is_first ? first : step;
    Eigen::VectorXd next = is_first ? p[0] : Eigen::VectorXd(2 * p[i] - p[i - 1]);
    double correction = 1.0;
    for (int newton = 0; newton < 20 && correction > 1e-13; ++newton) {
      std::vector<Eigen::VectorXd> blocks = {next, p[i]};
      if (!is_first) blocks.push_back(p[i - 1]);
      Eigen::VectorXd r;
      std::vector<Eigen::MatrixXd> jacobians;
      ASSERT_TRUE(testing_util::EvaluateCost(residual, blocks, &r, &jacobians));
      const Eigen::VectorXd delta = jacobians[0].partialPivLu().solve(r);
      next -= delta;
      correction = delta.norm();
    }
    ASSERT_LE(correction, 1e-13) << "Newton did not converge at step " << i;
    p.push_back(next);
  }
  const Eigen::Vector3d velocity = (p[num_steps] - p[num_steps - 1]).segment<3>(c) / h;
  const double terminal = std::sqrt(mass * g / (options.density * 0.2 * 0.2));
  EXPECT_NEAR(-velocity.z(), terminal, 1e-6 * terminal);
  EXPECT_LT(velocity.head<2>().norm(), 1e-9);
  EXPECT_LT(p[num_steps].tail(3).norm(), 1e-9);
  // Halfway through the first time scale it is still well below v_t (the test is not vacuous).
  const double early = -(p[3] - p[2])[c + 2] / h;
  EXPECT_LT(early, 0.7 * terminal);
}

}  // namespace
}  // namespace deformplan
