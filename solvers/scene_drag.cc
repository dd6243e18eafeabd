#include "solvers/scene_drag.h"

#include <cmath>
#include <sstream>
#include <utility>

#include <glog/logging.h>

#include "core/body/body_cubature.h"

namespace deformplan {

StatusOr<DragSum> ParseDragSum(const std::string& name) {
  if (name == "cubature") return DragSum::kCubature;
  if (name == "full") return DragSum::kFull;
  return Status::Error("drag sum '" + name + "' is not one of: cubature, full");
}

const char* ToString(DragSum sum) {
  switch (sum) {
    case DragSum::kCubature: return "cubature";
    case DragSum::kFull: return "full";
  }
  LOG(FATAL) << "unknown DragSum " << static_cast<int>(sum);
  return "";
}

SceneDragOptions::SceneDragOptions() {
  trainer.method = CubatureMethod::kGreedyNnls;
  trainer.tolerance = 0.03;
}

bool SceneDragOptions::IsValid(std::string* why) const {
  std::ostringstream s;
  std::string trainer_why;
  if (!trainer.IsValid(&trainer_why)) {
    s << "SceneDragOptions.trainer: " << trainer_why;
  } else if (training_pairs < 1) {
    s << "SceneDragOptions.training_pairs = " << training_pairs << " must be ≥ 1";
  } else if (heldout_pairs < 1) {
    s << "SceneDragOptions.heldout_pairs = " << heldout_pairs << " must be ≥ 1";
  } else if (!(pose_amplitude > 0 && pose_amplitude <= 1)) {
    s << "SceneDragOptions.pose_amplitude = " << pose_amplitude << " must be in (0, 1]";
  } else {
    return true;
  }
  if (why != nullptr) *why = s.str();
  return false;
}

StatusOr<SceneDrag> BuildSceneDrag(const FluidDrag& full, const Eigen::Matrix3Xd& rest,
                                   const Eigen::MatrixXd& modes,
                                   const Eigen::VectorXd& eigenvalues,
                                   const SceneDragOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  if (options.sum == DragSum::kFull) return SceneDrag{full, std::nullopt};
  CHECK_EQ(modes.cols(), eigenvalues.size());
  CHECK_GT(eigenvalues.minCoeff(), 0.0);
  const Eigen::VectorXd frequencies = eigenvalues.cwiseSqrt();  // rad/s
  DragPosePairOptions pairs;
  pairs.modal_scale = TrainingModalScale(rest, modes, options.pose_amplitude);
  pairs.modal_rate = pairs.modal_scale * frequencies.minCoeff();
  pairs.num_pairs = options.training_pairs;
  pairs.seed = options.seed;
  StatusOr<DragPosePairs> training =
      SampleDragPosePairs(full.model().layout(), frequencies, full.time_step(), pairs);
  if (!training.ok()) return training.status();
  pairs.num_pairs = options.heldout_pairs;
  pairs.seed = options.seed + 1;
  StatusOr<DragPosePairs> heldout =
      SampleDragPosePairs(full.model().layout(), frequencies, full.time_step(), pairs);
  if (!heldout.ok()) return heldout.status();
  CubatureOptions trainer = options.trainer;
  trainer.balance_blocks = FrameRowBlocks(full.model().num_modes());
  StatusOr<DragCubature> cubature =
      TrainDragCubature(full, training.value(), heldout.value(), trainer);
  if (!cubature.ok()) return Status::Error("drag cubature: " + cubature.status().message());
  return SceneDrag{std::move(cubature.value().drag), std::move(cubature.value().result)};
}

}  // namespace deformplan
