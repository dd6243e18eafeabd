#include "residuals/modal_amplitude_residual.h"

#include <cmath>

#include <glog/logging.h>

#include "residuals/linear_task_residual.h"

namespace deformplan {

Eigen::MatrixXd ModalSelector(const FrameLayout& layout) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(layout.r, layout.dof());
  s.middleCols(layout.u(), layout.r).setIdentity();
  return s;
}

double ModalScale(double total_mass, double body_size) {
  CHECK_GT(total_mass, 0.0);
  CHECK_GT(body_size, 0.0);
  return std::sqrt(total_mass) * body_size;
}

std::unique_ptr<ceres::CostFunction> MakeModalAmplitudeResidual(const FrameLayout& layout,
                                                                double scale, double weight) {
  CHECK_GT(scale, 0.0);
  // Linear in p: the shared linear residual with a zero target.
  return std::make_unique<LinearTaskResidual>(ModalSelector(layout),
                                              std::vector<double>{1.0 / scale},
                                              Eigen::VectorXd::Zero(layout.r), weight);
}

}  // namespace deformplan
