// A hook for external forces in C_EOM that are functions of the trajectory rather than free
// variables (docs/method.md §2: in swimming, f_E follows from the body's motion through the fluid).
#ifndef DEFORMPLAN_CORE_MODEL_GENERALIZED_FORCE_H_
#define DEFORMPLAN_CORE_MODEL_GENERALIZED_FORCE_H_

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// A generalized external force Q(p_{i+1}, p_i) ∈ R^n on the configuration p_{i+1} of the step
// i → i+1 (so it may depend on the step's velocity (p_{i+1} − p_i)/h). EomResidual subtracts
// it from g_i like the contact term Σ_j (∂v_j/∂p)ᵀ f_j. Implementations are immutable and
// safe to evaluate from many threads at once.
class GeneralizedForce {
 public:
  virtual ~GeneralizedForce() = default;

  // Q (n) at p_next = p_{i+1}, p_now = p_i (n each); when non-null also ∂Q/∂p_{i+1} and
  // ∂Q/∂p_i (n × n each). Outputs are resized.
  virtual void Evaluate(const Eigen::VectorXd& p_next, const Eigen::VectorXd& p_now,
                        Eigen::VectorXd* force, Eigen::MatrixXd* d_next,
                        Eigen::MatrixXd* d_now) const = 0;

  // The mesh vertices Evaluate reads through the model: at p_{i+1} to first order, and at p_i
  // to first order with Jacobians and positions only without (the curvature at p_{i+1} goes
  // through ReducedModel::ContractVertexHessians), so that an objective can ask a FrameCache.
  virtual const std::vector<int>& vertices() const = 0;

  // The same force read through `model` (e.g. a CachedReducedModel over a FrameCache, whose
  // answers equal the original model's); `model` must outlive the copy.
  virtual std::unique_ptr<GeneralizedForce> WithModel(const ReducedModel& model) const = 0;

  // The same force for steps of `time_step` s (> 0) instead of its own: a forward simulator
  // that halves a step it cannot solve needs the drag of the shorter step.
  virtual std::unique_ptr<GeneralizedForce> WithTimeStep(double time_step) const = 0;

  // Evaluate from vertex evaluations the caller already has, for a caller that evaluates many
  // p_{i+1} against one p_i (a forward-simulation step) and has its own vertex sums at p_{i+1}:
  // `next` holds EvaluateVertices(p_{i+1}, ·, kFirst) with vertices() at columns [offset,
  // offset + |vertices()|), `now_positions` (3 × |vertices()|) their positions at p_i. Q is
  // Σ_j (∂v_j/∂p)ᵀ F_j over vertices(), so ∂Q/∂p_{i+1} is `first_order` (if non-null, n × n:
  // the part through ∂F/∂p) plus the curvature Σ_j F_jᵀ ∂²v_j/∂p², which this leaves to the
  // caller (ReducedModel::ContractVertexHessians with the weights F, in one contraction with
  // the caller's own sums): `vertex_forces` gets F (3 × |vertices()|), `force` Q (n).
  virtual void EvaluateAtVertices(const VertexEvaluation& next, int offset,
                                  const Eigen::Matrix3Xd& now_positions, Eigen::VectorXd* force,
                                  Eigen::MatrixXd* first_order,
                                  Eigen::Matrix3Xd* vertex_forces) const = 0;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_GENERALIZED_FORCE_H_
