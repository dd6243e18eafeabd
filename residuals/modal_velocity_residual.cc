#include "residuals/modal_velocity_residual.h"

#include <glog/logging.h>

#include "residuals/linear_task_residual.h"
#include "residuals/modal_amplitude_residual.h"

namespace deformplan {

std::unique_ptr<ceres::CostFunction> MakeModalVelocityResidual(const FrameLayout& layout,
                                                               double time_step, double scale,
                                                               double weight) {
  CHECK_GT(time_step, 0.0);
  CHECK_GT(scale, 0.0);
  const double rate = 1.0 / (time_step * scale);
  return std::make_unique<LinearTaskResidual>(ModalSelector(layout),
                                              std::vector<double>{rate, -rate},
                                              Eigen::VectorXd::Zero(layout.r), weight);
}

}  // namespace deformplan
