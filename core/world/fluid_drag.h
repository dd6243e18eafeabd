// Fluid drag for swimming (paper §4.3.2; docs/method.md §2): pressure drag on the surface
// patches that move into the fluid, summed into a generalized force on p_{i+1}.
//
// Patch abc with corners x_a, x_b, x_c at p_{i+1} and y_a, y_b, y_c at p_i:
//   N = ½ (x_b − x_a) × (x_c − x_a)      area vector, A = |N|, n = N / A (outward),
//   v = (x̄ − ȳ) / h − v_fluid             centroid velocity relative to the fluid,
//   s = nᵀv                               normal speed (> 0: the patch moves into the fluid),
//   f = −ρ A φ(s) n = −ρ φ(s) N,          φ(s) = m_ε(s) s,
// applied at the centroid x̄, so the generalized force is Q = Σ_abc w_abc J̄_abcᵀ f_abc with
// J̄ = ∂x̄/∂p_{i+1} (the derivative of W_DRAG Σ P_DRAG,abc with f held, Eq. 4.15).
//
// Smoothing: m_ε(s) = s σ(s/ε) is a smooth max(0, s), σ(t) = 6t⁵ − 15t⁴ + 10t³ on [0, 1] the
// quintic smoothstep (0 below, 1 above). So φ(s) = 0 exactly for s ≤ 0 (faces moving away
// from the fluid feel no pressure), φ(s) = s² exactly for s ≥ ε (the closed form ρ A v²), and
// φ is C² everywhere, joins included, so the drag Jacobians the P-step's Levenberg–Marquardt
// uses are continuously differentiable (the unsmoothed max(0, s) s is only C¹). The drag
// differs from the unsmoothed one only for 0 < s < ε, by less than ρ A ε².
//
// Gravity and buoyancy: the drag adds no buoyancy. A swimmer is neutrally buoyant (its density
// equals the fluid's), so buoyancy cancels its weight and acts at its centre of mass; swimming
// scenes express that with zero gravity (scenes/swimmer.json: "gravity": [0, 0, 0]). A body
// that is not neutrally buoyant carries its net weight (m − ρ V_body) g as the model's gravity.
#ifndef DEFORMPLAN_CORE_WORLD_FLUID_DRAG_H_
#define DEFORMPLAN_CORE_WORLD_FLUID_DRAG_H_

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/model/generalized_force.h"
#include "core/model/reduced_model.h"
#include "core/base/status.h"

namespace deformplan {

struct FluidDragOptions {
  double density = 1000.0;                                   // ρ, kg/m³; > 0.
  Eigen::Vector3d fluid_velocity = Eigen::Vector3d::Zero();  // v_fluid, uniform flow, m/s.
  double smoothing_velocity = 1e-3;                          // ε of m_ε, m/s; > 0.

  // False, naming the field and value in *why, if a field is out of range or not finite.
  bool IsValid(std::string* why) const;
};

// φ(s) = m_ε(s) s (see the file comment) and, when non-null, dφ/ds.
double DragMagnitude(double normal_speed, double epsilon, double* derivative);

// Drag of one patch and its derivatives in the corner positions.
struct PatchDrag {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // f, N (world frame).
  Eigen::Matrix<double, 3, 9> d_next;               // ∂f/∂(x_a, x_b, x_c), at p_{i+1}.
  Eigen::Matrix<double, 3, 9> d_now;                // ∂f/∂(y_a, y_b, y_c), at p_i.
};

// `next`, `now`: 3 × 3 corner positions (columns a, b, c) at p_{i+1} and p_i; h > 0. A patch
// of zero deformed area has no normal and feels no drag.
PatchDrag EvaluatePatchDrag(const Eigen::Matrix3d& next, const Eigen::Matrix3d& now,
                            double time_step, const FluidDragOptions& options);

// The generalized drag force of a weighted patch set on a reduced model: every surface patch
// with unit weight (the full sum), or a drag cubature's patches and weights. Immutable; the
// model must outlive it.
class FluidDrag final : public GeneralizedForce {
 public:
  // triangles: 3 × K outward patches (mesh vertex indices, e.g. SurfacePatches::triangles or a
  // cubature's subset); weights: K non-negative w_abc; time_step: h, s. Fails on invalid
  // options, h ≤ 0, a vertex index outside the model, or mismatched or negative weights.
  static StatusOr<FluidDrag> Create(const ReducedModel& model, const Eigen::Matrix3Xi& triangles,
                                    const Eigen::VectorXd& weights, const FluidDragOptions& options,
                                    double time_step);

  void Evaluate(const Eigen::VectorXd& p_next, const Eigen::VectorXd& p_now, Eigen::VectorXd* force,
                Eigen::MatrixXd* d_next, Eigen::MatrixXd* d_now) const override;
  void EvaluateAtVertices(const VertexEvaluation& next, int offset,
                          const Eigen::Matrix3Xd& now_positions, Eigen::VectorXd* force,
                          Eigen::MatrixXd* first_order,
                          Eigen::Matrix3Xd* vertex_forces) const override;
  const std::vector<int>& vertices() const override { return vertices_; }
  std::unique_ptr<GeneralizedForce> WithModel(const ReducedModel& model) const override;
  std::unique_ptr<GeneralizedForce> WithTimeStep(double time_step) const override;

  // 3 × K: each patch's world-frame drag f_abc (unweighted).
  Eigen::Matrix3Xd PatchForces(const Eigen::VectorXd& p_next, const Eigen::VectorXd& p_now) const;
  // n × K: each patch's generalized drag J̄_abcᵀ f_abc (unweighted), the items of the drag
  // cubature: Q = Σ_k w_k · column k.
  Eigen::MatrixXd GeneralizedPatchForces(const Eigen::VectorXd& p_next,
                                         const Eigen::VectorXd& p_now) const;

  int num_patches() const { return static_cast<int>(triangles_.cols()); }
  const ReducedModel& model() const { return *model_; }
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }
  const Eigen::VectorXd& weights() const { return weights_; }
  const FluidDragOptions& options() const { return options_; }
  double time_step() const { return time_step_; }

 private:
  FluidDrag(const ReducedModel& model, Eigen::Matrix3Xi triangles, Eigen::VectorXd weights,
            const FluidDragOptions& options, double time_step);

  // Corner positions of patch k from per-vertex positions ordered like vertices_.
  Eigen::Matrix3d Corners(const Eigen::Ref<const Eigen::Matrix3Xd>& positions, int k) const;
  // Q, F and the parts of ∂Q/∂p_{i+1} and ∂Q/∂p_i through ∂F (each if non-null) from the
  // vertices at p_{i+1} (columns [offset, offset + |vertices_|) of `next`) and at p_i
  // (`now_positions`; `now_jacobians` ordered like vertices_, needed for `d_now`).
  void Accumulate(const VertexEvaluation& next, int offset, const Eigen::Matrix3Xd& now_positions,
                  const std::vector<Eigen::Matrix3Xd>* now_jacobians, Eigen::VectorXd* force,
                  Eigen::MatrixXd* d_next, Eigen::MatrixXd* d_now,
                  Eigen::Matrix3Xd* vertex_forces) const;

  const ReducedModel* model_;
  Eigen::Matrix3Xi triangles_;  // 3 × K mesh vertex indices.
  Eigen::VectorXd weights_;     // K.
  FluidDragOptions options_;
  double time_step_;
  std::vector<int> vertices_;  // The distinct mesh vertices of the patches, ascending.
  Eigen::Matrix3Xi slots_;     // 3 × K: each corner's position in vertices_.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_FLUID_DRAG_H_
