// The rotation-strain reduced model (Pan, Bao, Huang 2015; docs/method.md §1):
//   v_j(p) = R(w) x̂_j(u) + c,
// x̂(u) the mesh reconstructed from the per-element RS deformation gradients
// F̃_e = exp([ω_e]×)(I + S(σ_e)), (ω_e, σ_e) = B_e u, with its centre of mass at the origin, and
//   P(p) = Σ_e V_e (μ |S_e|² + λ/2 tr(S_e)²) − M gᵀ c = ½ uᵀ K_RS u − M gᵀ c.
// Unlike the linear modal model, large bending rotates elements instead of shearing and
// stretching them, so volumes are preserved. The reconstruction is pluggable: exact
// (RsExactReconstruction) or subspace/cubature (RsFastPath).
#ifndef DEFORMPLAN_CORE_MODEL_RS_MODEL_H_
#define DEFORMPLAN_CORE_MODEL_RS_MODEL_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fem/fem.h"
#include "core/model/reduced_model.h"
#include "core/model/rs_reconstruction.h"
#include "core/base/status.h"

namespace deformplan {

struct RsModelOptions {
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // g, m/s² (world frame).

  // False, naming the field and value in *why, if gravity is not finite.
  bool IsValid(std::string* why) const;
};

class RsModel final : public ReducedModel {
 public:
  // basis: the 3V × r modes Φ that define u (as given to the reconstruction); reconstruction:
  // built for the same fem and basis (its r and V must match).
  static StatusOr<std::unique_ptr<RsModel>> Create(
      const FemModel& fem, const Eigen::MatrixXd& basis,
      std::unique_ptr<const RsReconstruction> reconstruction, const RsModelOptions& options);

  // Shorthands: the exact sparse-solve reconstruction, and the subspace fast path with an
  // optional element cubature (empty elements and weights: all elements, weight 1).
  static StatusOr<std::unique_ptr<RsModel>> CreateExact(const FemModel& fem,
                                                        const Eigen::MatrixXd& basis,
                                                        const RsModelOptions& options);
  static StatusOr<std::unique_ptr<RsModel>> CreateFast(const FemModel& fem,
                                                       const Eigen::MatrixXd& basis,
                                                       const Eigen::MatrixXd& subspace_basis,
                                                       const std::vector<int>& elements,
                                                       const Eigen::VectorXd& weights,
                                                       const RsModelOptions& options);

  int num_modes() const override { return reconstruction_->num_modes(); }
  int num_vertices() const override { return reconstruction_->num_vertices(); }
  const Eigen::VectorXd& vertex_masses() const override { return masses_; }
  double total_mass() const override { return total_mass_; }

  void EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                        Derivatives derivatives, VertexEvaluation* out) const override;
  double Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                   Eigen::MatrixXd* hessian) const override;
  // The reconstruction's contraction (RsFastPath contracts before differentiating twice).
  Eigen::MatrixXd ContractShapeHessians(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                                        const Eigen::Matrix3Xd& body_weights) const override {
    return reconstruction_->ContractShapeHessians(p.head(num_modes()), vertices, body_weights);
  }

  const RsReconstruction& reconstruction() const { return *reconstruction_; }
  const Eigen::MatrixXd& rs_stiffness() const { return stiffness_; }  // r × r K_RS.

 private:
  RsModel() = default;

  std::unique_ptr<const RsReconstruction> reconstruction_;
  Eigen::VectorXd masses_;
  double total_mass_ = 0.0;
  Eigen::MatrixXd stiffness_;
  RsModelOptions options_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_RS_MODEL_H_
