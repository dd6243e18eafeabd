#include "solvers/rotation_swept.h"

#include "core/math/rotation.h"

namespace deformplan {

double RotationSwept(const std::vector<Eigen::Vector3d>& rotation_vectors) {
  double swept = 0;
  for (size_t i = 1; i < rotation_vectors.size(); ++i) {
    const Eigen::Matrix3d step = RotationFromVector(rotation_vectors[i]) *
                                 RotationFromVector(rotation_vectors[i - 1]).transpose();
    swept += RotationVectorFromMatrix(step).norm();
  }
  return swept;
}

double RotationSwept(const PlanProblem& plan, const Trajectory& frames) {
  std::vector<Eigen::Vector3d> w;
  for (int i = 0; i < frames.cols(); ++i) w.push_back(frames.col(i).segment<3>(plan.model->layout().w()));
  return RotationSwept(w);
}

}  // namespace deformplan
