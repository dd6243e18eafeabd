#include "residuals/modal_velocity_residual.h"

#include <glog/logging.h>

#include "residuals/linear_task_residual.h"
#include "residuals/modal_amplitude_residual.h"

namespace deformplan {

std::unique_ptr<ceres::CostFunction> MakeModalVelocityResidual(const FrameLayout& layout,
                                                               double time_step, double weight) {
  CHECK_GT(time_step, 0.0);
  return std::make_unique<LinearTaskResidual>(
      ModalSelector(layout), std::vector<double>{1.0 / time_step, -1.0 / time_step},
      Eigen::VectorXd::Zero(layout.r), weight);
}

}  // namespace deformplan
