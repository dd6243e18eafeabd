// The fluid drag a swimming plan evaluates (seed §4.3.2 with the drag cubature of Eq. 4.15,
// method.md §2 "Swimming", §6): every surface patch with unit weight, or a trained weighted
// subset of them. The subset depends on the fluid and the time step, so it is trained when
// the plan is built, through the model the plan evaluates.
#ifndef DEFORMPLAN_SOLVERS_SCENE_DRAG_H_
#define DEFORMPLAN_SOLVERS_SCENE_DRAG_H_

#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/cubature/cubature.h"
#include "core/cubature/drag_cubature.h"
#include "core/world/fluid_drag.h"

namespace deformplan {

enum class DragSum {
  kCubature,  // The trained drag cubature set (the default: its cost does not grow with K).
  kFull,      // Every patch, weight 1 (the reference the cubature approximates; for checking).
};
StatusOr<DragSum> ParseDragSum(const std::string& name);  // "cubature" or "full".
const char* ToString(DragSum sum);

struct SceneDragOptions {
  DragSum sum = DragSum::kCubature;
  // Greedy NNLS on the u, c and w rows balanced (as the kinetic set), at 3% training error
  // for a held-out error near 5% (test/benchmarks/drag_benchmark.cc).
  CubatureOptions trainer;
  int training_pairs = 400;  // Sampled steps (p_i, p_{i+1}) trained on; ≥ 1.
  int heldout_pairs = 50;    // Steps the reported held-out error is measured on; ≥ 1.
  // Pose amplitude: one σ of the softest mode moves its largest vertex by this fraction of
  // the bounding-box diagonal; its rate is that amplitude at the mode's own frequency. In (0, 1].
  double pose_amplitude = 0.2;
  uint64_t seed = 1;  // Held-out steps use seed + 1.

  SceneDragOptions();
  bool IsValid(std::string* why) const;
};

struct SceneDrag {
  FluidDrag drag;                        // What the plan evaluates.
  std::optional<CubatureResult> trained;  // kCubature: the set's size and errors.
};

// `full`: every surface patch with unit weight. `rest` (3 × V), `modes` (3V × r) and
// `eigenvalues` (r, positive) of the body scale the training poses.
StatusOr<SceneDrag> BuildSceneDrag(const FluidDrag& full, const Eigen::Matrix3Xd& rest,
                                   const Eigen::MatrixXd& modes,
                                   const Eigen::VectorXd& eigenvalues,
                                   const SceneDragOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_SCENE_DRAG_H_
