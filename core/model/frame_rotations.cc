#include "core/model/frame_rotations.h"

#include <glog/logging.h>

#include <cmath>

#include "core/math/rotation.h"

namespace deformplan {

Eigen::Vector3d ReanchorRotationVector(const Eigen::Vector3d& w) {
  constexpr double kTwoPi = 2.0 * M_PI;
  const double theta = w.norm();
  const double turns = std::round(theta / kTwoPi);
  if (turns == 0) return w;  // Also covers w = 0, which has no direction.
  return w * ((theta - turns * kTwoPi) / theta);
}

void ReanchorFrameRotations(const FrameLayout& layout, int first, Eigen::MatrixXd* frames) {
  CHECK_EQ(frames->rows(), layout.dof());
  CHECK_GE(first, 0);
  for (Eigen::Index i = first; i < frames->cols(); ++i) {
    auto w = frames->col(i).segment<3>(layout.w());
    w = ReanchorRotationVector(w);
  }
}

void UnwrapFrameRotations(const FrameLayout& layout, Eigen::MatrixXd* frames) {
  CHECK_EQ(frames->rows(), layout.dof());
  Eigen::Matrix3Xd w = frames->middleRows(layout.w(), 3);
  UnwrapRotationVectors(&w);
  frames->middleRows(layout.w(), 3) = w;
}

}  // namespace deformplan
