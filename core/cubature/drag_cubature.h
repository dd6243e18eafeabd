// The drag cubature (Eq. 4.15, docs/method.md §6): a small weighted subset of the patches whose
// generalized drag matches the full sum over sampled pose pairs (p_i, p_{i+1}), trained with
// the one cubature trainer (core/cubature/cubature.h) on the drag force, not on an energy.
#ifndef DEFORMPLAN_CORE_CUBATURE_DRAG_CUBATURE_H_
#define DEFORMPLAN_CORE_CUBATURE_DRAG_CUBATURE_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "core/cubature/cubature.h"
#include "core/world/fluid_drag.h"
#include "core/model/reduced_model.h"
#include "core/base/status.h"

namespace deformplan {

// Steps p_i → p_{i+1} = p_i + h ṗ: p_i = (u, 0, w) with u drawn as in SampleModalCoordinates
// (An, Kim, James 2008) and w ~ N(0, rotation² I); ṗ = (u̇, ċ, ẇ) with u̇ drawn the same way at
// `modal_rate`, ċ ~ N(0, linear_speed² I), ẇ ~ N(0, angular_speed² I). The translation c_i is
// left at 0: in a uniform flow the drag does not depend on it.
struct DragPosePairOptions {
  int num_pairs = 100;         // S ≥ 1.
  double modal_scale = 0.5;    // σ of the softest mode's u; > 0.
  double modal_rate = 2.0;     // σ of the softest mode's u̇, 1/s; > 0.
  double rotation = 1.0;       // σ of each component of w, rad; ≥ 0.
  double linear_speed = 0.3;   // σ of each component of ċ, m/s; ≥ 0.
  double angular_speed = 1.0;  // σ of each component of ẇ, rad/s; ≥ 0.
  uint64_t seed = 1;

  bool IsValid(std::string* why) const;
};

struct DragPosePairs {
  Eigen::MatrixXd next;  // n × S: p_{i+1} per pair.
  Eigen::MatrixXd now;   // n × S: p_i per pair.
  int num_pairs() const { return static_cast<int>(next.cols()); }
};

// `frequencies` (r, positive): the modal frequencies that scale the u draws; h > 0.
StatusOr<DragPosePairs> SampleDragPosePairs(const FrameLayout& layout,
                                            const Eigen::VectorXd& frequencies, double time_step,
                                            const DragPosePairOptions& options);

// Training data: in pair s, item k contributes patch k's generalized drag J̄_kᵀ f_k (d = n).
class DragCubatureSamples final : public CubatureSamples {
 public:
  // Both must outlive the samples.
  DragCubatureSamples(const FluidDrag& drag, const DragPosePairs& pairs);
  int num_items() const override { return drag_.num_patches(); }
  int num_samples() const override { return pairs_.num_pairs(); }
  int dimension() const override { return drag_.model().dof(); }
  void Contributions(int sample, Eigen::MatrixXd* contributions) const override;

 private:
  const FluidDrag& drag_;
  const DragPosePairs& pairs_;
};

struct DragCubature {
  FluidDrag drag;         // The selected patches with their cubature weights.
  CubatureResult result;  // Support, fraction kept, training and held-out errors.
};

// Trains on `training`, measures on `heldout`. `full` must hold every patch with unit weight
// (the sum to approximate). Errors: non-unit weights in `full`, and the trainer's errors.
StatusOr<DragCubature> TrainDragCubature(const FluidDrag& full, const DragPosePairs& training,
                                         const DragPosePairs& heldout,
                                         const CubatureOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_CUBATURE_DRAG_CUBATURE_H_
