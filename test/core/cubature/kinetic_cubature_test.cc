#include "core/cubature/kinetic_cubature.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "core/mesh/box_tet_mesh.h"
#include "core/cubature/cubature.h"
#include "core/fem/fem.h"
#include "core/model/linear_modal_model.h"

namespace deformplan {
namespace {

// Quadratic displacement fields (bending and twisting shapes) as the modes: then v_j, ∂v_j/∂p
// and A_j are quadratic in the rest position X_j, each contribution is a quartic polynomial in
// X_j, and the vertex sum is a fixed linear function of the 35 mass moments Σ_j m_j X_j^α,
// |α| ≤ 4. Non-negative weights on at most 35 vertices match all of them (Carathéodory), so an
// exact cubature exists and must carry over to unseen poses.
TEST(KineticCubature, ReproducesTheMassWeightedVertexSumOnHeldOutFrames) {
  const TetMesh mesh = MakeBoxTetMesh({8, 6, 4}, {2.0, 1.5, 1.0}, {-1.0, -0.75, -0.5});
  const StatusOr<FemModel> fem = BuildFemModel(mesh, Material());
  ASSERT_TRUE(fem.ok()) << fem.status().message();
  const int v_count = mesh.num_vertices(), r = 4;
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(3 * v_count, r);
  for (int j = 0; j < v_count; ++j) {
    const Eigen::Vector3d x = mesh.rest.col(j);
    basis(3 * j + 2, 0) = x.x() * x.x();                                        // bend in z along x
    basis(3 * j + 1, 1) = x.x() * x.x();                                        // bend in y along x
    basis.block<3, 1>(3 * j, 2) = x.x() * Eigen::Vector3d(0.0, -x.z(), x.y());  // twist
    basis(3 * j + 0, 3) = x.y() * x.z();                                        // shear
  }
  const Eigen::VectorXd stiffness = (Eigen::VectorXd(r) << 1.0, 2.0, 5.0, 9.0).finished();
  StatusOr<std::unique_ptr<LinearModalModel>> model = LinearModalModel::Create(
      mesh.rest, fem.value().vertex_masses, basis, stiffness, LinearModalModelOptions());
  ASSERT_TRUE(model.ok()) << model.status().message();

  const Eigen::VectorXd frequencies = stiffness.cwiseSqrt();
  KineticFrameSampling sampling;
  sampling.num_samples = 30;
  sampling.modal_scale = 0.2;
  sampling.seed = 51;
  const StatusOr<std::vector<Eigen::MatrixXd>> training_frames =
      SampleKineticFrames(frequencies, sampling);
  sampling.seed = 61;
  const StatusOr<std::vector<Eigen::MatrixXd>> heldout_frames =
      SampleKineticFrames(frequencies, sampling);
  ASSERT_TRUE(training_frames.ok() && heldout_frames.ok());
  const KineticCubatureSamples training(*model.value(), training_frames.value());
  const KineticCubatureSamples heldout(*model.value(), heldout_frames.value());
  CubatureOptions options;
  options.tolerance = 1e-8;
  const StatusOr<CubatureResult> result = TrainCubature(training, &heldout, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_TRUE(result.value().reached_tolerance);
  EXPECT_TRUE((result.value().weights.array() > 0).all());
  EXPECT_LE(result.value().heldout_error, options.tolerance);
  EXPECT_LE(result.value().indices.size(), 35u);  // Of 315 vertices.
}

// Σ_j g_j is the gradient in p_{i+1} of ½ Σ_j m_j |A_j|² (A_j depends on p_{i+1} through
// v_j(p_{i+1}) with unit coefficient), which central differences check independently.
TEST(KineticCubature, ContributionsSumToTheGradientOfTheAccelerationEnergy) {
  const TetMesh mesh = MakeBoxTetMesh({2, 2, 1}, {1.0, 0.8, 0.4});
  const StatusOr<FemModel> fem = BuildFemModel(mesh, Material());
  ASSERT_TRUE(fem.ok()) << fem.status().message();
  const int v_count = mesh.num_vertices(), r = 2;
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(3 * v_count, r);
  for (int j = 0; j < v_count; ++j) {
    basis(3 * j + 2, 0) = mesh.rest(0, j) * mesh.rest(0, j);
    basis(3 * j + 0, 1) = mesh.rest(1, j);
  }
  const Eigen::Vector2d stiffness(1.0, 3.0);
  StatusOr<std::unique_ptr<LinearModalModel>> model = LinearModalModel::Create(
      mesh.rest, fem.value().vertex_masses, basis, stiffness, LinearModalModelOptions());
  ASSERT_TRUE(model.ok()) << model.status().message();
  KineticFrameSampling sampling;
  sampling.num_samples = 3;
  sampling.step = 0.5;
  const StatusOr<std::vector<Eigen::MatrixXd>> frames =
      SampleKineticFrames(stiffness.cwiseSqrt(), sampling);
  ASSERT_TRUE(frames.ok()) << frames.status().message();
  const KineticCubatureSamples samples(*model.value(), frames.value());
  ASSERT_EQ(samples.num_items(), v_count);
  ASSERT_EQ(samples.dimension(), r + 6);

  std::vector<int> all(v_count);
  for (int j = 0; j < v_count; ++j) all[j] = j;
  auto energy = [&](const Eigen::MatrixXd& triple) {
    VertexEvaluation a, b, c;
    model.value()->EvaluateVertices(triple.col(0), all, Derivatives::kNone, &a);
    model.value()->EvaluateVertices(triple.col(1), all, Derivatives::kNone, &b);
    model.value()->EvaluateVertices(triple.col(2), all, Derivatives::kNone, &c);
    const Eigen::Matrix3Xd acceleration = c.positions - 2 * b.positions + a.positions;
    return 0.5 * (acceleration.colwise().squaredNorm().transpose().array() *
                  fem.value().vertex_masses.array())
                     .sum();
  };
  for (int s = 0; s < samples.num_samples(); ++s) {
    Eigen::MatrixXd g;
    samples.Contributions(s, &g);
    const Eigen::VectorXd sum = g.rowwise().sum();
    constexpr double kStep = 1e-6;
    for (int k = 0; k < r + 6; ++k) {
      Eigen::MatrixXd plus = frames.value()[s], minus = frames.value()[s];
      plus(k, 2) += kStep;
      minus(k, 2) -= kStep;
      const double numeric = (energy(plus) - energy(minus)) / (2 * kStep);
      EXPECT_NEAR(sum(k), numeric, 1e-6 * (1.0 + std::abs(numeric)))
          << "sample " << s << " p_" << k;
    }
  }
}

TEST(KineticCubature, FramesAreDeterministicNeighboursWithinTheStep) {
  const Eigen::Vector3d frequencies(1.0, 2.0, 4.0);
  KineticFrameSampling sampling;
  sampling.num_samples = 20;
  sampling.translation = 2.0;
  sampling.rotation = 0.5;
  sampling.step = 0.25;
  const StatusOr<std::vector<Eigen::MatrixXd>> a = SampleKineticFrames(frequencies, sampling);
  const StatusOr<std::vector<Eigen::MatrixXd>> b = SampleKineticFrames(frequencies, sampling);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.value().size(), 20u);
  for (size_t s = 0; s < a.value().size(); ++s) {
    const Eigen::MatrixXd& t = a.value()[s];
    ASSERT_EQ(t.rows(), 9);
    ASSERT_EQ(t.cols(), 3);
    EXPECT_EQ(t, b.value()[s]);
    for (int k = 3; k < 9; ++k) {
      const double range = k < 6 ? sampling.translation : sampling.rotation;
      EXPECT_LE(std::abs(t(k, 1)), range);
      EXPECT_LE(std::abs(t(k, 1) - t(k, 0)), sampling.step * range);
      EXPECT_LE(std::abs(t(k, 2) - t(k, 1)), sampling.step * range);
    }
  }
  sampling.step = 0;
  EXPECT_FALSE(SampleKineticFrames(frequencies, sampling).ok());
}

}  // namespace
}  // namespace deformplan
