// Rotation-strain (RS) coordinates of an element (Pan, Bao, Huang 2015): the per-element map
// y_e = B_e u ∈ R^9 from reduced coordinates u to (ω_e, σ_e), the deformation gradient it
// stands for, F̃_e = exp([ω_e]×) (I + S(σ_e)), with derivatives in u, and the RS strain energy.
#ifndef DEFORMPLAN_CORE_MODEL_RS_COORDINATES_H_
#define DEFORMPLAN_CORE_MODEL_RS_COORDINATES_H_

#include <Eigen/Core>

#include "core/fem/fem.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// y = (ω, σ): ω (3) rotation vector, σ (6) symmetric stretch (xx, yy, zz, xy, xz, yz).
constexpr int kRsDimension = 9;
using RsElementMap = Eigen::Matrix<double, kRsDimension, Eigen::Dynamic>;  // B_e: 9 × r.

// The 12 × r rows of a 3V × r basis for element e's four corners (x_e ordering of G_e).
Eigen::Matrix<double, 12, Eigen::Dynamic> ElementBasis(const TetMesh& mesh, int e,
                                                       const Eigen::MatrixXd& basis);

// B_e for the basis rows of one element: each column's displacement gradient D = G_e φ_e is
// split into the axial vector of its skew part (ω) and its symmetric part (σ), so that
// F̃ = I + D to first order.
RsElementMap MakeRsElementMap(const ElementGradientOperator& gradient,
                              const Eigen::Matrix<double, 12, Eigen::Dynamic>& element_basis);

// S(σ): the symmetric 3 × 3 matrix of a stretch vector.
Eigen::Matrix3d StretchMatrix(const Eigen::Matrix<double, 6, 1>& sigma);

// Symmetric r × r matrices (Hessians in u) are stored packed: the upper triangle column by
// column, entry (i, j) with i ≤ j at j (j + 1) / 2 + i, r (r + 1) / 2 entries in all. Halves
// the products and solves that carry second derivatives.
inline int PackedSymmetricSize(int r) { return r * (r + 1) / 2; }
inline int PackedSymmetricIndex(int i, int j) {
  return i <= j ? j * (j + 1) / 2 + i : i * (i + 1) / 2 + j;
}

// vec F̃_e(u) (column-major 9) with, on request, ∂/∂u (9 × r) and ∂²/∂u² (9 × r(r+1)/2, row c
// the packed Hessian of (vec F̃)_c, so weighted sums over c are one matrix product).
struct RsElementJet {
  Eigen::Matrix<double, 9, 1> deformation;
  Eigen::Matrix<double, 9, Eigen::Dynamic> first;
  Eigen::Matrix<double, 9, Eigen::Dynamic> second;
};
void EvaluateRsElement(const RsElementMap& map, const Eigen::VectorXd& u, Derivatives derivatives,
                       RsElementJet* jet);

// Σ_c coefficients_c ∂²(vec F̃)_c/∂u² = B_eᵀ H_e (r × r): writes the 9 × r factor H_e into
// `factor`, without forming the 9 Hessians (the coefficients are contracted into the
// rotation's derivatives first). A caller summing over elements stacks the factors and the
// maps and forms Σ_e B_eᵀ H_e as one matrix product.
void ContractedRsElementHessianFactor(const RsElementMap& map, const Eigen::VectorXd& u,
                                      const Eigen::Matrix<double, 9, 1>& coefficients,
                                      Eigen::Ref<RsElementMap> factor);

// The RS strain energy Σ_e V_e (μ |S_e|² + λ/2 tr(S_e)²) is quadratic in u, ½ uᵀ K_RS u, because
// σ_e = B_σ,e u is linear: returns the r × r K_RS over all elements of `fem` for a 3V × r basis.
// Rotation-invariant by construction; equals Φᵀ K Φ (the linear stiffness) for the same basis.
Eigen::MatrixXd RsStiffness(const FemModel& fem, const Eigen::MatrixXd& basis);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_RS_COORDINATES_H_
