#include "solvers/rotation_swept.h"

#include "core/math/rotation.h"

namespace deformplan {

double RotationSwept(const std::vector<Eigen::Matrix3d>& rotations) {
  double swept = 0;
  for (size_t i = 1; i < rotations.size(); ++i)
    swept += RotationVectorFromMatrix(rotations[i] * rotations[i - 1].transpose()).norm();
  return swept;
}

double RotationSwept(const PlanProblem& plan, const Trajectory& frames) {
  std::vector<Eigen::Matrix3d> rotations;
  for (int i = 0; i < frames.cols(); ++i)
    rotations.push_back(RotationFromVector(frames.col(i).segment<3>(plan.model->layout().w())));
  return RotationSwept(rotations);
}

}  // namespace deformplan
