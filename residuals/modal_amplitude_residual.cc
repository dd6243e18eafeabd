#include "residuals/modal_amplitude_residual.h"

#include "residuals/linear_task_residual.h"

namespace deformplan {

Eigen::MatrixXd ModalSelector(const FrameLayout& layout) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(layout.r, layout.dof());
  s.middleCols(layout.u(), layout.r).setIdentity();
  return s;
}

std::unique_ptr<ceres::CostFunction> MakeModalAmplitudeResidual(const FrameLayout& layout,
                                                                double weight) {
  // Linear in p: the shared linear residual with a zero target.
  return std::make_unique<LinearTaskResidual>(ModalSelector(layout), std::vector<double>{1.0},
                                              Eigen::VectorXd::Zero(layout.r), weight);
}

}  // namespace deformplan
