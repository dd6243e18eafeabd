// The body-frame shape x̂(u) of a rotation-strain model: the mesh that best matches the RS
// deformation gradients F̃_e(u), with its centre of mass at the origin. Two implementations:
// RsExactReconstruction (sparse solve over the full mesh) and RsFastPath (Euclidean subspace,
// optionally cubature-approximated).
#ifndef DEFORMPLAN_CORE_MODEL_RS_RECONSTRUCTION_H_
#define DEFORMPLAN_CORE_MODEL_RS_RECONSTRUCTION_H_

#include <vector>

#include <Eigen/Core>

#include "core/model/reduced_model.h"
#include "core/model/rigid_motion.h"

namespace deformplan {

// Immutable after construction and safe to evaluate from many threads at once.
class RsReconstruction {
 public:
  virtual ~RsReconstruction() = default;
  virtual int num_modes() const = 0;     // r
  virtual int num_vertices() const = 0;  // V

  // x̂_j(u) for each j in `vertices` with the derivatives asked for; for kFirstAndSecond the
  // Hessians are always filled (the shape is not linear in u).
  virtual void EvaluateShape(const Eigen::VectorXd& u, const std::vector<int>& vertices,
                             Derivatives derivatives, BodyShape* shape) const = 0;

  // Σ_k Σ_a weights(a, k) ∂²(x̂_{vertices[k]})_a/∂u² (r × r; body-frame `weights`, 3 × K).
  // The default contracts EvaluateShape's Hessians.
  virtual Eigen::MatrixXd ContractShapeHessians(const Eigen::VectorXd& u,
                                                const std::vector<int>& vertices,
                                                const Eigen::Matrix3Xd& weights) const;
};

// Writes the second derivatives of one vertex, given as 3 rows of r(r+1)/2 (row a: the packed
// symmetric ∂²(x̂_j)_a/∂u², see PackedSymmetricIndex), in BodyShape's 3r × r layout.
void UnpackVertexHessian(const Eigen::Ref<const Eigen::MatrixXd>& rows, int r,
                         Eigen::MatrixXd* hessian);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_RS_RECONSTRUCTION_H_
