#include "core/rs_reconstruction.h"

#include <glog/logging.h>

namespace deformplan {

void UnpackVertexHessian(const Eigen::Ref<const Eigen::MatrixXd>& rows, int r,
                         Eigen::MatrixXd* hessian) {
  CHECK_EQ(rows.rows(), 3);
  CHECK_EQ(rows.cols(), r * r);
  hessian->resize(3 * r, r);
  for (int a = 0; a < 3; ++a) {
    for (int j = 0; j < r; ++j) hessian->block(a * r, j, r, 1) = rows.block(a, j * r, 1, r).transpose();
  }
}

}  // namespace deformplan
