// The linear modal model: v_j(p) = R(w) (X_j + Φ_j u) + c with potential ½ uᵀΛu − M gᵀc.
// Cheap and exact to differentiate, but linearized rotations inflate volumes under large
// deformation (see RsModel for the remedy).
#ifndef DEFORMPLAN_CORE_MODEL_LINEAR_MODAL_MODEL_H_
#define DEFORMPLAN_CORE_MODEL_LINEAR_MODAL_MODEL_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model/reduced_model.h"
#include "core/base/status.h"

namespace deformplan {

struct LinearModalModelOptions {
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // g, m/s² (world frame).

  // False, naming the field and value in *why, if gravity is not finite.
  bool IsValid(std::string* why) const;
};

class LinearModalModel final : public ReducedModel {
 public:
  // rest: 3 × V rest positions X; masses: V lumped masses (> 0); basis: 3V × r modes Φ
  // (x, y, z interleaved per vertex); stiffness: r modal stiffnesses Λ (≥ 0, the eigenvalues
  // for M-orthonormal modes). X is re-centred at its centre of mass and each mode has its
  // mass-weighted mean removed, so that c is the centre of mass for every u.
  static StatusOr<std::unique_ptr<LinearModalModel>> Create(
      const Eigen::Matrix3Xd& rest, const Eigen::VectorXd& masses, const Eigen::MatrixXd& basis,
      const Eigen::VectorXd& stiffness, const LinearModalModelOptions& options);

  int num_modes() const override { return static_cast<int>(stiffness_.rows()); }
  int num_vertices() const override { return static_cast<int>(rest_.cols()); }
  const Eigen::VectorXd& vertex_masses() const override { return masses_; }
  double total_mass() const override { return total_mass_; }

  void EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                        Derivatives derivatives, VertexEvaluation* out) const override;
  double Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                   Eigen::MatrixXd* hessian) const override;
  // x̂ = X + Φu is linear in u: no curvature.
  Eigen::MatrixXd ContractShapeHessians(const Eigen::VectorXd&, const std::vector<int>&,
                                        const Eigen::Matrix3Xd&) const override {
    return Eigen::MatrixXd::Zero(num_modes(), num_modes());
  }

  const Eigen::Matrix3Xd& centred_rest() const { return rest_; }  // 3 × V, centre of mass at 0.
  const Eigen::MatrixXd& basis() const { return basis_; }         // 3V × r, mass-centred.

 private:
  LinearModalModel(Eigen::Matrix3Xd rest, Eigen::VectorXd masses, Eigen::MatrixXd basis,
                   const Eigen::VectorXd& stiffness, const LinearModalModelOptions& options);

  Eigen::Matrix3Xd rest_;
  Eigen::VectorXd masses_;
  double total_mass_;
  Eigen::MatrixXd basis_;
  Eigen::MatrixXd stiffness_;  // r × r diagonal Λ.
  LinearModalModelOptions options_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_LINEAR_MODAL_MODEL_H_
