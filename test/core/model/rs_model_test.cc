#include "core/model/rs_model.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/math/centre_of_mass.h"
#include "core/model/linear_modal_model.h"
#include "core/math/rotation.h"
#include "core/model/rs_coordinates.h"
#include "core/model/rs_fast_path.h"
#include "test/testing/dense_modes.h"
#include "test/testing/reduced_model_checker.h"

namespace deformplan {
namespace {

FemModel Beam(const Eigen::Vector3i& cells, const Eigen::Vector3d& size) {
  Material material;
  material.youngs_modulus = 1e5;
  material.poisson_ratio = 0.4;
  auto fem = BuildFemModel(MakeBoxTetMesh(cells, size, {0.3, -0.1, 0.2}), material);
  CHECK(fem.ok()) << fem.status().message();
  return std::move(fem).value();
}

// Modes scaled to a maximum vertex displacement of 1 per unit coordinate, so u of order 0.3
// is a large deformation of this ~1 m beam.
Eigen::MatrixXd UnitModes(const FemModel& fem, int r) {
  Eigen::MatrixXd basis = testing::ComputeDenseModes(fem, r).basis;
  for (int k = 0; k < r; ++k) basis.col(k) /= basis.col(k).cwiseAbs().maxCoeff();
  return basis;
}

// The full mass-centred displacement space: identity columns of every coordinate but vertex
// 0's (RsFastPath removes their mass-weighted mean, which spans the 3V − 3 centred space).
Eigen::MatrixXd FullSubspace(const FemModel& fem) {
  const int n = 3 * fem.num_vertices();
  return Eigen::MatrixXd::Identity(n, n).rightCols(n - 3);
}

std::vector<int> AllVertices(int v) {
  std::vector<int> all(v);
  std::iota(all.begin(), all.end(), 0);
  return all;
}

std::unique_ptr<RsModel> Exact(const FemModel& fem, const Eigen::MatrixXd& basis,
                               const Eigen::Vector3d& gravity = Eigen::Vector3d::Zero()) {
  RsModelOptions options;
  options.gravity = gravity;
  auto model = RsModel::CreateExact(fem, basis, options);
  CHECK(model.ok()) << model.status().message();
  return std::move(model).value();
}

std::unique_ptr<RsModel> FastFull(const FemModel& fem, const Eigen::MatrixXd& basis) {
  RsModelOptions options;
  options.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  auto model = RsModel::CreateFast(fem, basis, FullSubspace(fem), {}, {}, options);
  CHECK(model.ok()) << model.status().message();
  return std::move(model).value();
}

class RsModelTest : public ::testing::Test {
 protected:
  FemModel fem_ = Beam({3, 1, 1}, {1.5, 0.5, 0.5});
  Eigen::MatrixXd basis_ = UnitModes(fem_, 4);
};

TEST_F(RsModelTest, AtZeroDeformationIsTheRestShapeMovedRigidly) {
  const auto model = Exact(fem_, basis_);
  const FrameLayout layout = model->layout();
  Eigen::VectorXd p = Eigen::VectorXd::Zero(layout.dof());
  const Eigen::Vector3d c(1.0, 2.0, -3.0), w(-0.5, 2.0, 0.7);
  p.segment<3>(layout.c()) = c;
  p.segment<3>(layout.w()) = w;
  VertexEvaluation e;
  model->EvaluateVertices(p, AllVertices(fem_.num_vertices()), Derivatives::kNone, &e);
  const Eigen::Vector3d com = CentreOfMass(fem_.mesh.rest, fem_.vertex_masses);
  const Eigen::Matrix3Xd expected =
      (RotationFromVector(w) * (fem_.mesh.rest.colwise() - com)).colwise() + c;
  EXPECT_LT((e.positions - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(RsModelTest, CentreOfMassIsTheTranslationForAnyDeformation) {
  for (const auto& model : {Exact(fem_, basis_), FastFull(fem_, basis_)}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const Eigen::VectorXd p = testing::RandomConfiguration(*model, seed, 0.5);
      VertexEvaluation e;
      model->EvaluateVertices(p, AllVertices(fem_.num_vertices()), Derivatives::kNone, &e);
      const Eigen::Vector3d c = p.segment<3>(model->layout().c());
      EXPECT_LT((CentreOfMass(e.positions, fem_.vertex_masses) - c).norm(), 1e-12);
    }
  }
}

TEST_F(RsModelTest, PotentialIsZeroAtRestAndInvariantUnderRigidMotion) {
  const auto model = Exact(fem_, basis_);
  const FrameLayout layout = model->layout();
  EXPECT_EQ(model->Potential(Eigen::VectorXd::Zero(layout.dof()), nullptr, nullptr), 0.0);
  Eigen::VectorXd p = testing::RandomConfiguration(*model, 4, 0.5);
  const double reference = model->Potential(p, nullptr, nullptr);
  EXPECT_GT(reference, 0.0);
  p.segment<3>(layout.c()) = Eigen::Vector3d(-4, 1, 9);
  p.segment<3>(layout.w()) = Eigen::Vector3d(3.0, -1.0, 0.5);
  EXPECT_NEAR(model->Potential(p, nullptr, nullptr), reference, 1e-12 * reference);
}

TEST_F(RsModelTest, GravityPotentialIsMinusMassTimesGravityDotTranslation) {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const auto model = Exact(fem_, basis_, g);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(model->dof());
  p.segment<3>(model->layout().c()) = Eigen::Vector3d(0.0, 0.0, 2.0);
  EXPECT_NEAR(model->Potential(p, nullptr, nullptr), fem_.total_mass() * 9.81 * 2.0,
              1e-12 * fem_.total_mass() * 20);
}

TEST_F(RsModelTest, ExactPathDerivativesMatchCentralDifferences) {
  const auto model = Exact(fem_, basis_, Eigen::Vector3d(0.0, 0.0, -9.81));
  const std::vector<int> vertices = {0, 7, fem_.num_vertices() - 1};
  for (unsigned seed = 20; seed < 23; ++seed) {
    const Eigen::VectorXd p = testing::RandomConfiguration(*model, seed, 0.6);
    EXPECT_TRUE(testing::CheckReducedModelDerivatives(*model, p, vertices)) << "seed " << seed;
  }
}

TEST_F(RsModelTest, FastPathDerivativesMatchCentralDifferences) {
  const auto model = FastFull(fem_, basis_);
  const std::vector<int> vertices = {1, 9, fem_.num_vertices() - 2};
  for (unsigned seed = 30; seed < 33; ++seed) {
    const Eigen::VectorXd p = testing::RandomConfiguration(*model, seed, 0.6);
    EXPECT_TRUE(testing::CheckReducedModelDerivatives(*model, p, vertices)) << "seed " << seed;
  }
}

// ContractVertexHessians against central differences of the gradient it differentiates,
// g(p) = Σ_k J_k(p)ᵀ W_k with W held (the numeric side reads only first derivatives).
::testing::AssertionResult ContractionMatchesCentralDifferences(const ReducedModel& model,
                                                               const Eigen::VectorXd& p,
                                                               const std::vector<int>& vertices,
                                                               const Eigen::Matrix3Xd& weights) {
  const auto gradient = [&](const Eigen::VectorXd& x) {
    VertexEvaluation eval;
    model.EvaluateVertices(x, vertices, Derivatives::kFirst, &eval);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(model.dof());
    for (size_t k = 0; k < vertices.size(); ++k) g += eval.jacobians[k].transpose() * weights.col(k);
    return g;
  };
  Eigen::MatrixXd contracted, from_evaluated;
  model.ContractVertexHessians(p, vertices, weights, &contracted);
  // The caller's own first derivatives give the same contraction, bit for bit.
  VertexEvaluation evaluated;
  model.EvaluateVertices(p, vertices, Derivatives::kFirst, &evaluated);
  model.ContractVertexHessians(p, vertices, weights, &from_evaluated, &evaluated);
  if (from_evaluated != contracted)
    return ::testing::AssertionFailure()
           << "ContractVertexHessians with `evaluated` differs by "
           << (from_evaluated - contracted).lpNorm<Eigen::Infinity>();
  return testing::CheckJacobian(gradient, contracted, p, testing::DerivativeCheckOptions(),
                                "contracted vertex Hessians");
}

TEST_F(RsModelTest, ContractedVertexHessiansMatchCentralDifferences) {
  const auto exact = Exact(fem_, basis_);
  // The fast path on a subspace of modes and an element subset with non-unit weights.
  std::vector<int> elements;
  for (int e = 0; e < fem_.num_tets(); e += 3) elements.push_back(e);
  const Eigen::VectorXd weights = Eigen::VectorXd::LinSpaced(elements.size(), 2.0, 4.0);
  auto subset = RsModel::CreateFast(fem_, basis_, UnitModes(fem_, 8), elements, weights, {});
  ASSERT_TRUE(subset.ok()) << subset.status().message();
  const std::vector<int> vertices = {0, 5, 9, fem_.num_vertices() - 1};
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (const ReducedModel* model : {static_cast<const ReducedModel*>(exact.get()),
                                    static_cast<const ReducedModel*>(subset.value().get())}) {
    for (unsigned seed = 50; seed < 53; ++seed) {
      const Eigen::VectorXd p = testing::RandomConfiguration(*model, seed, 0.6);
      const Eigen::Matrix3Xd w = Eigen::Matrix3Xd::NullaryExpr(
          3, vertices.size(), [&] { return normal(rng); });
      EXPECT_TRUE(ContractionMatchesCentralDifferences(*model, p, vertices, w)) << "seed " << seed;
    }
  }
}

TEST_F(RsModelTest, FastPathWithFullSubspaceAndAllElementsEqualsExactPath) {
  const auto exact = Exact(fem_, basis_);
  const auto fast = FastFull(fem_, basis_);
  const std::vector<int> vertices = AllVertices(fem_.num_vertices());
  for (unsigned seed = 40; seed < 43; ++seed) {
    const Eigen::VectorXd p = testing::RandomConfiguration(*exact, seed, 0.6);
    VertexEvaluation a, b;
    exact->EvaluateVertices(p, vertices, Derivatives::kFirstAndSecond, &a);
    fast->EvaluateVertices(p, vertices, Derivatives::kFirstAndSecond, &b);
    EXPECT_LT((a.positions - b.positions).cwiseAbs().maxCoeff(), 1e-10);
    for (size_t j = 0; j < vertices.size(); ++j) {
      EXPECT_LT((a.jacobians[j] - b.jacobians[j]).cwiseAbs().maxCoeff(), 1e-10) << j;
      EXPECT_LT((a.hessians[j] - b.hessians[j]).cwiseAbs().maxCoeff(), 1e-10) << j;
    }
  }
}

TEST_F(RsModelTest, SmallDeformationsReproduceTheLinearModesToFirstOrder) {
  const auto model = Exact(fem_, basis_);
  const int r = model->num_modes();
  const std::vector<int> vertices = AllVertices(fem_.num_vertices());
  Eigen::MatrixXd centred_basis = basis_;
  RemoveMassWeightedMean(fem_.vertex_masses, &centred_basis);
  const Eigen::Matrix3Xd rest =
      fem_.mesh.rest.colwise() - CentreOfMass(fem_.mesh.rest, fem_.vertex_masses);
  // ∂x̂/∂u at u = 0 is exactly the (mass-centred) basis.
  VertexEvaluation at_rest;
  model->EvaluateVertices(Eigen::VectorXd::Zero(r + 6), vertices, Derivatives::kFirst, &at_rest);
  for (int j = 0; j < fem_.num_vertices(); ++j) {
    EXPECT_LT((at_rest.jacobians[j].leftCols(r) - centred_basis.middleRows<3>(3 * j))
                  .cwiseAbs().maxCoeff(), 1e-11);
  }
  // And the deviation from X + Φu is second order: halving u quarters it.
  const Eigen::VectorXd direction = Eigen::Vector4d(0.3, -0.2, 0.25, 0.1);
  double previous = 0.0;
  for (double scale : {1e-2, 5e-3}) {
    Eigen::VectorXd p = Eigen::VectorXd::Zero(r + 6);
    p.head(r) = scale * direction;
    VertexEvaluation e;
    model->EvaluateVertices(p, vertices, Derivatives::kNone, &e);
    const Eigen::VectorXd linear = Eigen::Map<const Eigen::VectorXd>(rest.data(), rest.size()) +
                                   centred_basis * p.head(r);
    const double deviation =
        (Eigen::Map<const Eigen::VectorXd>(e.positions.data(), e.positions.size()) - linear)
            .cwiseAbs().maxCoeff();
    if (previous > 0) {
      EXPECT_NEAR(previous / deviation, 4.0, 0.2);
    }
    previous = deviation;
  }
  EXPECT_GT(previous, 0.0);
}

TEST(RsModel, RejectsMismatchedBasisAndDisconnectedMesh) {
  const FemModel fem = Beam({2, 1, 1}, {1.0, 0.5, 0.5});
  EXPECT_FALSE(RsModel::CreateExact(fem, Eigen::MatrixXd::Zero(5, 2), {}).ok());
  EXPECT_FALSE(RsModel::CreateFast(fem, UnitModes(fem, 2), FullSubspace(fem), {0, 99},
                                   Eigen::Vector2d(1.0, 1.0), {})
                   .ok());
  EXPECT_FALSE(RsModel::CreateFast(fem, UnitModes(fem, 2), FullSubspace(fem), {0},
                                   Eigen::VectorXd::Constant(1, -1.0), {})
                   .ok());
  // Two boxes side by side without shared vertices: L has two translation null spaces.
  TetMesh two = fem.mesh;
  const TetMesh other = MakeBoxTetMesh({1, 1, 1}, {0.5, 0.5, 0.5}, {5.0, 0.0, 0.0});
  two.rest.conservativeResize(3, fem.num_vertices() + other.num_vertices());
  two.rest.rightCols(other.num_vertices()) = other.rest;
  two.tets.conservativeResize(4, fem.num_tets() + other.num_tets());
  two.tets.rightCols(other.num_tets()) = other.tets.array() + fem.num_vertices();
  auto split = BuildFemModel(two, fem.material);
  ASSERT_TRUE(split.ok());
  const auto model = RsModel::CreateExact(
      split.value(), Eigen::MatrixXd::Zero(3 * two.num_vertices(), 1), {});
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.status().message().find("connected"), std::string::npos);
}

// Largest |det F_e − 1| over elements of a deformed 3 × V shape.
double MaxVolumeChange(const FemModel& fem, const Eigen::Matrix3Xd& positions) {
  double worst = 0.0;
  for (int e = 0; e < fem.num_tets(); ++e) {
    Eigen::Matrix<double, 12, 1> x;
    for (int a = 0; a < 4; ++a) x.segment<3>(3 * a) = positions.col(fem.mesh.tets(a, e));
    const Eigen::Matrix<double, 9, 1> f = fem.gradient_operators[e] * x;
    worst = std::max(worst, std::abs(Eigen::Map<const Eigen::Matrix3d>(f.data()).determinant() - 1));
  }
  return worst;
}

TEST(RsModel, LargeBendKeepsVolumesWhereTheLinearModelInflatesThem) {
  // A slender beam with an oblong section, so the first mode bends about its thin axis (a
  // square section has a degenerate pair that may bend diagonally).
  const FemModel fem = Beam({24, 2, 2}, {6.0, 0.5, 0.3});
  const testing::DenseModes modes = testing::ComputeDenseModes(fem, 1);  // first bending mode
  const auto rs = Exact(fem, modes.basis);
  auto linear_or = LinearModalModel::Create(fem.mesh.rest, fem.vertex_masses, modes.basis,
                                            modes.eigenvalues, LinearModalModelOptions());
  ASSERT_TRUE(linear_or.ok());
  const auto& linear = linear_or.value();

  // Amplitude that rotates the beam's ends 90° relative to each other: the element rotation
  // vectors ω_e = B_ω,e u are linear in u, so scale their largest spread to π/2.
  double spread = 0.0;
  std::vector<Eigen::Vector3d> omegas;
  for (int e = 0; e < fem.num_tets(); ++e)
    omegas.push_back(MakeRsElementMap(fem.gradient_operators[e],
                                      ElementBasis(fem.mesh, e, modes.basis)).col(0).head<3>());
  for (const Eigen::Vector3d& a : omegas)
    for (const Eigen::Vector3d& b : omegas) spread = std::max(spread, (a - b).norm());
  const double amplitude = 0.5 * M_PI / spread;

  Eigen::VectorXd p = Eigen::VectorXd::Zero(7);
  p[0] = amplitude;
  const std::vector<int> all = AllVertices(fem.num_vertices());
  VertexEvaluation rs_shape, linear_shape;
  rs->EvaluateVertices(p, all, Derivatives::kNone, &rs_shape);
  linear->EvaluateVertices(p, all, Derivatives::kNone, &linear_shape);

  // The ends really are curled by about 90°: compare the beam axis direction (∂x/∂X_0) at
  // the first and last element.
  const auto axis_direction = [&](const Eigen::Matrix3Xd& x, int e) {
    Eigen::Matrix<double, 12, 1> xe;
    for (int a = 0; a < 4; ++a) xe.segment<3>(3 * a) = x.col(fem.mesh.tets(a, e));
    return Eigen::Vector3d((fem.gradient_operators[e] * xe).head<3>().normalized());
  };
  const double bend = std::acos(std::clamp(
      axis_direction(rs_shape.positions, 0).dot(axis_direction(rs_shape.positions, fem.num_tets() - 1)),
      -1.0, 1.0));
  EXPECT_NEAR(bend, 0.5 * M_PI, 0.25);

  // The volume change the RS coordinates themselves prescribe, det(I + S(σ_e)) − 1: bending
  // strain of the mode (the far fibres stretch and compress), which any model must show.
  double strain_change = 0.0;
  for (int e = 0; e < fem.num_tets(); ++e) {
    const Eigen::Matrix<double, 9, 1> y =
        MakeRsElementMap(fem.gradient_operators[e], ElementBasis(fem.mesh, e, modes.basis)) *
        p.head(1);
    strain_change = std::max(
        strain_change,
        std::abs((Eigen::Matrix3d::Identity() + StretchMatrix(y.tail<6>())).determinant() - 1));
  }
  const double rs_change = MaxVolumeChange(fem, rs_shape.positions);
  const double linear_change = MaxVolumeChange(fem, linear_shape.positions);
  std::cout << "90° bend (measured " << bend * 180.0 / M_PI << "°), max element volume change: "
            << "RS " << 100.0 * rs_change << " % (its strain prescribes "
            << 100.0 * strain_change << " %), linear modal " << 100.0 * linear_change << " %\n";
  ::testing::Test::RecordProperty("bend_degrees", std::to_string(bend * 180.0 / M_PI));
  ::testing::Test::RecordProperty("rs_max_volume_change", std::to_string(rs_change));
  ::testing::Test::RecordProperty("rs_strain_volume_change", std::to_string(strain_change));
  ::testing::Test::RecordProperty("linear_max_volume_change", std::to_string(linear_change));
  // The RS shape adds (almost) nothing to the prescribed strain: rotations cost no volume.
  EXPECT_LT(rs_change, strain_change + 0.01);
  EXPECT_LT(rs_change, 0.08);
  EXPECT_GT(linear_change, 5.0 * rs_change);
}

}  // namespace
}  // namespace deformplan
