// The exact RS shape reconstruction (docs/method.md §1):
//   x̂(u) = argmin_x Σ_e V_e |G_e x − vec F̃_e(u)|²  subject to  Σ_j m_j x̂_j = 0,
// one prefactored sparse solve per evaluation over the whole mesh; derivatives in u follow by
// the chain rule through the same (linear) solve. For tests and small meshes: the cost grows
// with V (see RsFastPath for the V-independent path).
#ifndef DEFORMPLAN_CORE_MODEL_RS_EXACT_RECONSTRUCTION_H_
#define DEFORMPLAN_CORE_MODEL_RS_EXACT_RECONSTRUCTION_H_

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "core/fem/fem.h"
#include "core/model/rs_coordinates.h"
#include "core/model/rs_reconstruction.h"
#include "core/base/status.h"

namespace deformplan {

class RsExactReconstruction final : public RsReconstruction {
 public:
  // basis: 3V × r Euclidean modes Φ that define the RS coordinates (B_e from G_e Φ). Fails if
  // the basis has the wrong shape or the mesh is not connected (the least-squares problem
  // would not determine x̂ up to a translation).
  static StatusOr<std::unique_ptr<RsExactReconstruction>> Create(const FemModel& fem,
                                                                 const Eigen::MatrixXd& basis);

  int num_modes() const override { return num_modes_; }
  int num_vertices() const override { return static_cast<int>(masses_.size()); }
  void EvaluateShape(const Eigen::VectorXd& u, const std::vector<int>& vertices,
                     Derivatives derivatives, BodyShape* shape) const override;

 private:
  RsExactReconstruction() = default;

  int num_modes_ = 0;
  Eigen::VectorXd masses_;                              // V
  Eigen::Matrix4Xi tets_;                               // 4 × E
  std::vector<RsElementMap> maps_;                      // E of B_e (9 × r)
  std::vector<Eigen::Matrix<double, 12, 9>> weighted_gradient_transposes_;  // E of V_e G_eᵀ
  // L = Σ_e V_e G_eᵀ G_e with vertex 0 pinned (its 3 rows and columns removed): SPD for a
  // connected mesh. Pinning fixes the translation, which the centre-of-mass shift then resets.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> pinned_laplacian_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_RS_EXACT_RECONSTRUCTION_H_
