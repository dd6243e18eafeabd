#include "core/model/modal_potential.h"

#include <glog/logging.h>

#include "core/model/reduced_model.h"

namespace deformplan {

double QuadraticModalPotential(const Eigen::MatrixXd& stiffness, double total_mass,
                               const Eigen::Vector3d& gravity, const Eigen::VectorXd& p,
                               Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian) {
  const FrameLayout layout{static_cast<int>(stiffness.rows())};
  CHECK_EQ(stiffness.cols(), layout.r);
  CHECK_EQ(p.size(), layout.dof());
  const Eigen::VectorXd u = p.head(layout.r);
  const Eigen::Vector3d c = p.segment<3>(layout.c());
  const Eigen::VectorXd ku = stiffness * u;
  if (gradient != nullptr) {
    gradient->setZero(layout.dof());
    gradient->head(layout.r) = ku;
    gradient->segment<3>(layout.c()) = -total_mass * gravity;
  }
  if (hessian != nullptr) {
    hessian->setZero(layout.dof(), layout.dof());
    hessian->topLeftCorner(layout.r, layout.r) = stiffness;
  }
  return 0.5 * u.dot(ku) - total_mass * gravity.dot(c);
}

}  // namespace deformplan
