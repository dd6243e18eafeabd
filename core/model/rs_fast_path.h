// The fast RS shape reconstruction (docs/method.md §1, §6): x̂ = X + U z restricted to a Euclidean
// subspace U (linear modes plus modal derivatives), where
//   z(u) = (Uᵀ L U)⁻¹ Σ_e g_e(u),   g_e(u) = U_eᵀ G_eᵀ V_e vec(F̃_e(u) − I),
// L = Σ_e V_e G_eᵀ G_e. The element sum is what a cubature approximates: the path keeps only a
// chosen element subset T with weights w_e, z ≈ (UᵀLU)⁻¹ Σ_{e∈T} w_e g_e(u), so one evaluation
// costs O(|T| m r² + K m r²) for K vertices, independent of V.
#ifndef DEFORMPLAN_CORE_MODEL_RS_FAST_PATH_H_
#define DEFORMPLAN_CORE_MODEL_RS_FAST_PATH_H_

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Dense>

#include "core/fem/fem.h"
#include "core/model/rs_coordinates.h"
#include "core/model/rs_reconstruction.h"
#include "core/base/status.h"

namespace deformplan {

// z(u) (m) with, on request, ∂z/∂u (m × r) and ∂²z/∂u² (m × r(r+1)/2, row α the packed
// symmetric Hessian of z_α, see PackedSymmetricIndex).
struct SubspaceJet {
  Eigen::VectorXd z;
  Eigen::MatrixXd first;
  Eigen::MatrixXd second;
};

class RsFastPath final : public RsReconstruction {
 public:
  // rs_basis: 3V × r modes Φ defining the RS coordinates (B_e from G_e Φ).
  // subspace_basis: 3V × m Euclidean basis U (its mass-weighted mean is removed, so the centre of
  //   mass stays at the origin); Uᵀ L U must be positive definite.
  // elements, weights: the element subset T and its cubature weights (> 0); both empty means
  //   every element with weight 1 (exact within the subspace). Memory: 8 (9 r + 18 m) bytes per
  //   kept element plus 8 · 3V m for U.
  static StatusOr<std::unique_ptr<RsFastPath>> Create(const FemModel& fem,
                                                      const Eigen::MatrixXd& rs_basis,
                                                      const Eigen::MatrixXd& subspace_basis,
                                                      const std::vector<int>& elements,
                                                      const Eigen::VectorXd& weights);

  int num_modes() const override { return num_modes_; }
  int num_vertices() const override { return static_cast<int>(rest_.cols()); }
  int subspace_dimension() const { return static_cast<int>(subspace_basis_.cols()); }  // m
  const std::vector<int>& elements() const { return elements_; }  // T (mesh element indices)
  const Eigen::VectorXd& weights() const { return weights_; }     // |T|

  void EvaluateShape(const Eigen::VectorXd& u, const std::vector<int>& vertices,
                     Derivatives derivatives, BodyShape* shape) const override;

  // Contracts before differentiating twice: with x̂_j = X_j + U_j z, Σ_j λ_jᵀ ∂²x̂_j/∂u² =
  // νᵀ ∂²z/∂u² with ν = Σ_j U_jᵀ λ_j, and νᵀ (UᵀLU)⁻¹ Σ_e w_e P_eᵀ ∂²vec F̃_e/∂u² is a sum of
  // 9-vectors times the element Hessians, each contracted before it is formed
  // (ContractedRsElementHessianFactor, summed as one stacked product): O(|T| r²) instead of
  // O(|T| 9 m r² + K m r²).
  Eigen::MatrixXd ContractShapeHessians(const Eigen::VectorXd& u, const std::vector<int>& vertices,
                                        const Eigen::Matrix3Xd& weights) const override;

  // z(u) and its derivatives from the weighted element sum.
  void EvaluateSubspaceCoordinates(const Eigen::VectorXd& u, Derivatives derivatives,
                                   SubspaceJet* jet) const;

  // The unweighted terms of the element sum for a cubature trainer: column k (of m × |T|) is
  // g_{elements()[k]}(u); Σ_k weights()[k] · column k = (Uᵀ L U) z(u).
  void ElementContributions(const Eigen::VectorXd& u, Eigen::MatrixXd* contributions) const;

 private:
  RsFastPath() : id_(NextId()) {}
  static uint64_t NextId();  // Unique per instance, for the per-thread jet memo.

  uint64_t id_;

  int num_modes_ = 0;
  Eigen::Matrix3Xd rest_;            // 3 × V, centre of mass at the origin.
  // 3V × m, mass-centred U; row-major so the 3 × m block of one vertex is contiguous (K
  // scattered vertices of a large mesh then cost K cache-friendly reads, not 3K strided ones).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> subspace_basis_;
  std::vector<int> elements_;        // T
  Eigen::VectorXd weights_;          // |T|
  std::vector<RsElementMap> maps_;   // |T| of B_e (9 × r)
  Eigen::MatrixXd stacked_maps_;     // 9|T| × r: maps_ one below the other (for one GEMM).
  std::vector<Eigen::Matrix<double, 9, Eigen::Dynamic>> projections_;  // |T| of V_e G_e U_e (9 × m)
  // m × 9|T|: block k is w_k (Uᵀ L U)⁻¹ P_kᵀ, P_k = projections_[k], so z and its derivatives
  // are each one product with the elements' stacked jets (one large GEMM, not |T| small ones).
  Eigen::MatrixXd stacked_projection_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_RS_FAST_PATH_H_
