#include "core/math/centre_of_mass.h"

#include <glog/logging.h>

namespace deformplan {

Eigen::Vector3d CentreOfMass(const Eigen::Matrix3Xd& positions, const Eigen::VectorXd& masses) {
  CHECK_EQ(positions.cols(), masses.size());
  return positions * masses / masses.sum();
}

void RemoveMassWeightedMean(const Eigen::VectorXd& masses, Eigen::MatrixXd* basis) {
  const Eigen::Index v = masses.size();
  CHECK_EQ(basis->rows(), 3 * v);
  const double total = masses.sum();
  for (Eigen::Index k = 0; k < basis->cols(); ++k) {
    Eigen::Map<Eigen::Matrix3Xd> column(basis->col(k).data(), 3, v);
    column.colwise() -= column * masses / total;
  }
}

}  // namespace deformplan
