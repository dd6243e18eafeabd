// The body's configuration space for the optimizer: one frame configuration p = (u, c, w).
#ifndef DEFORMPLAN_CORE_MODEL_REDUCED_MODEL_H_
#define DEFORMPLAN_CORE_MODEL_REDUCED_MODEL_H_

#include <vector>

#include <Eigen/Core>

namespace deformplan {

// Layout of a frame configuration p ∈ R^n, n = r + 6:
//   p[0, r)     u  deformation coordinates (r = num_modes()),
//   p[r, r+3)   c  translation = centre of mass (world frame, m),
//   p[r+3, r+6) w  rotation vector, R(w) = exp([w]×).
struct FrameLayout {
  int r = 0;
  int dof() const { return r + 6; }
  int u() const { return 0; }
  int c() const { return r; }
  int w() const { return r + 3; }
};

// Vertex positions of one frame and, on request, their first and second derivatives in p.
struct VertexEvaluation {
  Eigen::Matrix3Xd positions;                 // 3 × K world positions v_j(p).
  std::vector<Eigen::Matrix3Xd> jacobians;    // K of 3 × n: ∂v_j/∂p.
  std::vector<Eigen::MatrixXd> hessians;      // K of 3n × n: rows [a n, (a+1) n) hold ∂²(v_j)_a/∂p².
};

// What to evaluate in ReducedModel::EvaluateVertices.
enum class Derivatives { kNone, kFirst, kFirstAndSecond };

// A reduced deformable model: immutable after construction, safe to evaluate from many
// threads at once.
class ReducedModel {
 public:
  virtual ~ReducedModel() = default;

  virtual int num_modes() const = 0;     // r
  virtual int num_vertices() const = 0;  // V of the full mesh
  FrameLayout layout() const { return FrameLayout{num_modes()}; }
  int dof() const { return num_modes() + 6; }

  virtual const Eigen::VectorXd& vertex_masses() const = 0;  // V lumped masses, kg.
  virtual double total_mass() const = 0;

  // v_j(p) for each j in `vertices`, with the derivatives asked for. `out` is resized.
  virtual void EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                                Derivatives derivatives, VertexEvaluation* out) const = 0;

  // Potential energy P(p) (elastic energy plus gravity −M gᵀc), with its gradient (n) and
  // Hessian (n × n) when the pointers are non-null.
  virtual double Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                           Eigen::MatrixXd* hessian) const = 0;

  // H = Σ_k Σ_a weights(a, k) ∂²(v_{vertices[k]})_a/∂p² (n × n, symmetric; `weights` 3 × K):
  // the curvature a force-weighted vertex sum adds to its Jacobian (C_EOM's kinetic, contact
  // and drag sums), without per-vertex Hessians. With v = R(w) x̂(u) + c the blocks with w
  // need only first derivatives (EvaluateVertices, which a cache answers): ∂²v/∂u∂w_l =
  // ∂R/∂w_l ∂x̂/∂u and ∂²v/∂w_l∂w_m = ∂²R/∂w_l∂w_m x̂; the uu block is
  // ContractShapeHessians with the weights in the body frame (Rᵀ W). `out` is resized.
  // `evaluated`, if non-null, is EvaluateVertices(p, vertices, kFirst or more): a caller that
  // has the Jacobians already (every Newton iteration of a replay step does) saves the
  // second evaluation, a third of the contraction's cost.
  void ContractVertexHessians(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                              const Eigen::Matrix3Xd& weights, Eigen::MatrixXd* out,
                              const VertexEvaluation* evaluated = nullptr) const;

  // Σ_k Σ_a body_weights(a, k) ∂²(x̂_{vertices[k]})_a/∂u² (r × r) at p's u. The default reads
  // the uu blocks of EvaluateVertices' Hessians at p's u with w = 0, c = 0.
  virtual Eigen::MatrixXd ContractShapeHessians(const Eigen::VectorXd& p,
                                                const std::vector<int>& vertices,
                                                const Eigen::Matrix3Xd& body_weights) const;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_REDUCED_MODEL_H_
