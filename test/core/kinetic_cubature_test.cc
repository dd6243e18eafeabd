// The kinetic term of C_EOM as a cubature over vertices (method.md §2, §6): items are the
// vertices j, contributing m_j (∂v_j/∂p)ᵀ A_j with A_j = v_j(p_{i+1}) − 2 v_j(p_i) + v_j(p_{i−1}),
// evaluated through a real ReducedModel.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <random>
#include <vector>

#include "core/box_tet_mesh.h"
#include "core/cubature.h"
#include "core/fem.h"
#include "core/linear_modal_model.h"

namespace deformplan {
namespace {

// Frame triples (p_{i−1}, p_i, p_{i+1}) of a reduced model; sample s contributes, per vertex,
// m_j (∂v_j/∂p_{i+1})ᵀ (v_j(p_{i+1}) − 2 v_j(p_i) + v_j(p_{i−1})) ∈ R^n.
class KineticSamples : public CubatureSamples {
 public:
  KineticSamples(const ReducedModel& model, std::vector<Eigen::MatrixXd> triples)
      : model_(model), triples_(std::move(triples)) {
    for (int j = 0; j < model.num_vertices(); ++j) vertices_.push_back(j);
  }
  int num_items() const override { return model_.num_vertices(); }
  int num_samples() const override { return static_cast<int>(triples_.size()); }
  int dimension() const override { return model_.dof(); }
  void Contributions(int sample, Eigen::MatrixXd* g) const override {
    const Eigen::MatrixXd& p = triples_[sample];  // n × 3: p_{i−1}, p_i, p_{i+1}.
    VertexEvaluation previous, current, next;
    model_.EvaluateVertices(p.col(0), vertices_, Derivatives::kNone, &previous);
    model_.EvaluateVertices(p.col(1), vertices_, Derivatives::kNone, &current);
    model_.EvaluateVertices(p.col(2), vertices_, Derivatives::kFirst, &next);
    const Eigen::Matrix3Xd acceleration =
        next.positions - 2.0 * current.positions + previous.positions;
    g->resize(dimension(), num_items());
    for (int j = 0; j < num_items(); ++j)
      g->col(j) = model_.vertex_masses()(j) * next.jacobians[j].transpose() * acceleration.col(j);
  }

 private:
  const ReducedModel& model_;
  std::vector<Eigen::MatrixXd> triples_;
  std::vector<int> vertices_;
};

// Poses p_i = (u, c, w) with u drawn by SampleModalCoordinates, c and w uniform, and neighbours
// p_{i±1} = p_i ± a random step, as consecutive frames of a trajectory would be.
std::vector<Eigen::MatrixXd> FrameTriples(const Eigen::VectorXd& frequencies, int samples,
                                          uint64_t seed) {
  const int r = static_cast<int>(frequencies.size()), n = r + 6;
  const Eigen::MatrixXd u = SampleModalCoordinates(frequencies, 0.2, samples, seed).value();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto random_vector = [&](int size, double scale) {
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v(i) = scale * uniform(rng);
    return v;
  };
  std::vector<Eigen::MatrixXd> triples;
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd p(n);
    p << u.col(s), random_vector(3, 1.0), random_vector(3, 1.0);
    Eigen::MatrixXd triple(n, 3);
    triple.col(0) = p - random_vector(n, 0.1);
    triple.col(1) = p;
    triple.col(2) = p + random_vector(n, 0.1);
    triples.push_back(triple);
  }
  return triples;
}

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
  const KineticSamples training(*model.value(), FrameTriples(frequencies, 30, 51));
  const KineticSamples heldout(*model.value(), FrameTriples(frequencies, 30, 52));
  CubatureOptions options;
  options.tolerance = 1e-8;
  const StatusOr<CubatureResult> result = TrainCubature(training, &heldout, options);
  ASSERT_TRUE(result.ok()) << result.status().message();
  EXPECT_TRUE(result.value().reached_tolerance);
  EXPECT_TRUE((result.value().weights.array() > 0).all());
  EXPECT_LE(result.value().heldout_error, options.tolerance);
  EXPECT_LE(result.value().indices.size(), 35u);  // Of 315 vertices.
}

}  // namespace
}  // namespace deformplan
