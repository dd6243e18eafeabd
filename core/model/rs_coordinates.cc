#include "core/model/rs_coordinates.h"

#include <array>

#include <glog/logging.h>

#include "core/math/rotation.h"

namespace deformplan {
namespace {

// Index pairs (a, b) of the stretch components, in σ order.
constexpr std::array<std::array<int, 2>, 6> kStretchPairs = {
    {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};

// ∂S/∂σ_m.
Eigen::Matrix3d StretchGenerator(int m) {
  Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
  e(kStretchPairs[m][0], kStretchPairs[m][1]) = 1.0;
  e(kStretchPairs[m][1], kStretchPairs[m][0]) = 1.0;
  return e;
}

Eigen::Matrix<double, 9, 1> Vec(const Eigen::Matrix3d& m) {
  return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(m.data());
}

// The 9 × 6 map σ ↦ vec(S(σ)).
Eigen::Matrix<double, 9, 6> VecStretchMap() {
  Eigen::Matrix<double, 9, 6> map;
  for (int m = 0; m < 6; ++m) map.col(m) = Vec(StretchGenerator(m));
  return map;
}

// The factors of ∂²F̃_c/∂u² = B_ωᵀ W_c B_ω + B_ωᵀ X_c B_σ + (B_ωᵀ X_c B_σ)ᵀ, with
// W_c = ∂²F̃_c/∂ω² (from ∂²R (I + S)) and X_c = ∂²F̃_c/∂ω∂σ (from ∂R/∂ω_k ∂S/∂σ_m);
// ∂²F̃/∂σ² = 0. `rotation` holds R(ω) to second order.
struct SecondOrderFactors {
  std::array<Eigen::Matrix3d, 9> w;              // w[c](k, l)
  std::array<Eigen::Matrix<double, 3, 6>, 9> x;  // x[c](k, m)
};

SecondOrderFactors MakeSecondOrderFactors(const RotationJet& rotation,
                                          const Eigen::Matrix3d& stretch) {
  SecondOrderFactors f;
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < 3; ++l) {
      const Eigen::Matrix<double, 9, 1> v = Vec(rotation.second[k][l] * stretch);
      for (int c = 0; c < 9; ++c) f.w[c](k, l) = v[c];
    }
    for (int m = 0; m < 6; ++m) {
      const Eigen::Matrix<double, 9, 1> v = Vec(rotation.first[k] * StretchGenerator(m));
      for (int c = 0; c < 9; ++c) f.x[c](k, m) = v[c];
    }
  }
  return f;
}

// *out += B_ωᵀ W B_ω + B_ωᵀ X B_σ + (B_ωᵀ X B_σ)ᵀ (r × r).
void AccumulateSecondOrder(const RsElementMap& map, const Eigen::Matrix3d& w,
                           const Eigen::Matrix<double, 3, 6>& x, Eigen::MatrixXd* out) {
  const auto b_rotation = map.topRows<3>();
  const auto b_stretch = map.bottomRows<6>();
  const Eigen::Matrix<double, 3, Eigen::Dynamic> x_b = x * b_stretch;
  Eigen::Matrix<double, 3, Eigen::Dynamic> w_b = x_b;
  w_b.noalias() += w * b_rotation;
  out->noalias() += b_rotation.transpose() * w_b;
  out->noalias() += x_b.transpose() * b_rotation;
}

}  // namespace

Eigen::Matrix<double, 12, Eigen::Dynamic> ElementBasis(const TetMesh& mesh, int e,
                                                       const Eigen::MatrixXd& basis) {
  Eigen::Matrix<double, 12, Eigen::Dynamic> rows(12, basis.cols());
  for (int a = 0; a < 4; ++a) rows.middleRows<3>(3 * a) = basis.middleRows<3>(3 * mesh.tets(a, e));
  return rows;
}

RsElementMap MakeRsElementMap(const ElementGradientOperator& gradient,
                              const Eigen::Matrix<double, 12, Eigen::Dynamic>& element_basis) {
  const Eigen::Matrix<double, 9, Eigen::Dynamic> d = gradient * element_basis;  // vec D per mode
  RsElementMap map(kRsDimension, element_basis.cols());
  // D_ij = d(i + 3j). ω = axial vector of (D − Dᵀ)/2; σ = entries of (D + Dᵀ)/2.
  const auto entry = [&](int i, int j) { return d.row(i + 3 * j); };
  map.row(0) = 0.5 * (entry(2, 1) - entry(1, 2));
  map.row(1) = 0.5 * (entry(0, 2) - entry(2, 0));
  map.row(2) = 0.5 * (entry(1, 0) - entry(0, 1));
  for (int m = 0; m < 6; ++m) {
    const int a = kStretchPairs[m][0], b = kStretchPairs[m][1];
    map.row(3 + m) = 0.5 * (entry(a, b) + entry(b, a));
  }
  return map;
}

Eigen::Matrix3d StretchMatrix(const Eigen::Matrix<double, 6, 1>& sigma) {
  Eigen::Matrix3d s;
  s << sigma[0], sigma[3], sigma[4],  //
      sigma[3], sigma[1], sigma[5],   //
      sigma[4], sigma[5], sigma[2];
  return s;
}

void EvaluateRsElement(const RsElementMap& map, const Eigen::VectorXd& u, Derivatives derivatives,
                       RsElementJet* jet) {
  const int r = static_cast<int>(map.cols());
  CHECK_EQ(u.size(), r);
  const Eigen::Matrix<double, 9, 1> y = map * u;
  const int order =
      derivatives == Derivatives::kNone ? 0 : (derivatives == Derivatives::kFirst ? 1 : 2);
  RotationJet rotation;
  EvaluateRotation(y.head<3>(), order, &rotation);
  const Eigen::Matrix3d stretch = Eigen::Matrix3d::Identity() + StretchMatrix(y.tail<6>());
  jet->deformation = Vec(rotation.rotation * stretch);
  if (order == 0) return;

  // ∂F̃/∂y (9 × 9): ∂/∂ω_k = ∂R/∂ω_k (I + S), ∂/∂σ_m = R ∂S/∂σ_m.
  Eigen::Matrix<double, 9, 9> dy;
  for (int k = 0; k < 3; ++k) dy.col(k) = Vec(rotation.first[k] * stretch);
  // R ∂S/∂σ_m without the product: column b of it is R's column a and column a is R's column
  // b (one column for a = b), the other column zero.
  for (int m = 0; m < 6; ++m) {
    const int a = kStretchPairs[m][0], b = kStretchPairs[m][1];
    Eigen::Matrix3d r_generator = Eigen::Matrix3d::Zero();
    r_generator.col(b) = rotation.rotation.col(a);
    r_generator.col(a) = rotation.rotation.col(b);
    dy.col(3 + m) = Vec(r_generator);
  }
  // Coefficient-wise: at 9 × 9 × r the blocked GEMM's packing cost more than the product.
  jet->first.noalias() = dy.lazyProduct(map);
  if (order == 1) return;

  const SecondOrderFactors factors = MakeSecondOrderFactors(rotation, stretch);
  jet->second.resize(9, PackedSymmetricSize(r));
  Eigen::MatrixXd hessian(r, r);
  for (int c = 0; c < 9; ++c) {
    hessian.setZero();
    AccumulateSecondOrder(map, factors.w[c], factors.x[c], &hessian);
    for (int j = 0; j < r; ++j)
      for (int i = 0; i <= j; ++i) jet->second(c, PackedSymmetricIndex(i, j)) = hessian(i, j);
  }
}

void ContractedRsElementHessianFactor(const RsElementMap& map, const Eigen::VectorXd& u,
                                      const Eigen::Matrix<double, 9, 1>& coefficients,
                                      Eigen::Ref<RsElementMap> factor) {
  CHECK_EQ(u.size(), map.cols());
  CHECK_EQ(factor.cols(), map.cols());
  const Eigen::Matrix<double, 9, 1> y = map * u;
  RotationJet rotation;
  EvaluateRotation(y.head<3>(), 2, &rotation);
  const Eigen::Matrix3d stretch = Eigen::Matrix3d::Identity() + StretchMatrix(y.tail<6>());
  // The coefficients as the 3 × 3 C with vec C = coefficients. Contracting first,
  //   W_kl = Σ_c C_c ∂²F̃_c/∂ω_k∂ω_l = ⟨C, ∂²R/∂ω_k∂ω_l (I + S)⟩ = ⟨C (I + S), ∂²R/∂ω_k∂ω_l⟩,
  //   X_km = ⟨C, ∂R/∂ω_k ∂S/∂σ_m⟩ = ⟨∂R/∂ω_kᵀ C, ∂S/∂σ_m⟩ (I + S symmetric),
  // costs 3 × 3 products instead of the 9 factors MakeSecondOrderFactors forms.
  const Eigen::Map<const Eigen::Matrix3d> c(coefficients.data());
  const Eigen::Matrix3d c_stretch = c * stretch;
  Eigen::Matrix3d w;
  Eigen::Matrix<double, 3, 6> x;
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < 3; ++l) w(k, l) = rotation.second[k][l].cwiseProduct(c_stretch).sum();
    const Eigen::Matrix3d a = rotation.first[k].transpose() * c;
    for (int m = 0; m < 6; ++m) {
      const int i = kStretchPairs[m][0], j = kStretchPairs[m][1];
      x(k, m) = i == j ? a(i, i) : a(i, j) + a(j, i);  // ⟨A, ∂S/∂σ_m⟩
    }
  }
  // B_ωᵀ W B_ω + B_ωᵀ X B_σ + (B_ωᵀ X B_σ)ᵀ = [B_ω; B_σ]ᵀ [W B_ω + X B_σ; Xᵀ B_ω].
  const auto b_rotation = map.topRows<3>();
  const auto b_stretch = map.bottomRows<6>();
  factor.topRows<3>().noalias() = w * b_rotation;
  factor.topRows<3>().noalias() += x * b_stretch;
  factor.bottomRows<6>().noalias() = x.transpose() * b_rotation;
}

Eigen::MatrixXd RsStiffness(const FemModel& fem, const Eigen::MatrixXd& basis) {
  CHECK_EQ(basis.rows(), 3 * fem.num_vertices());
  const Eigen::Matrix<double, 9, 6> vec_stretch = VecStretchMap();
  // ½ vec(S)ᵀ C vec(S) = μ|S|² + λ/2 tr(S)² for symmetric S.
  const Eigen::Matrix<double, 6, 6> stretch_elasticity =
      vec_stretch.transpose() * LinearElasticityMatrix(fem.material) * vec_stretch;
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(basis.cols(), basis.cols());
  for (int e = 0; e < fem.num_tets(); ++e) {
    const RsElementMap map =
        MakeRsElementMap(fem.gradient_operators[e], ElementBasis(fem.mesh, e, basis));
    const auto b_stretch = map.bottomRows<6>();
    stiffness.noalias() +=
        fem.element_volumes[e] * b_stretch.transpose() * stretch_elasticity * b_stretch;
  }
  return stiffness;
}

}  // namespace deformplan
