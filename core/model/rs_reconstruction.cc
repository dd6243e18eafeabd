#include "core/model/rs_reconstruction.h"

#include <glog/logging.h>

#include "core/model/rs_coordinates.h"

namespace deformplan {

void UnpackVertexHessian(const Eigen::Ref<const Eigen::MatrixXd>& rows, int r,
                         Eigen::MatrixXd* hessian) {
  CHECK_EQ(rows.rows(), 3);
  CHECK_EQ(rows.cols(), PackedSymmetricSize(r));
  hessian->resize(3 * r, r);
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < r; ++j)
      for (int i = 0; i < r; ++i) (*hessian)(a * r + i, j) = rows(a, PackedSymmetricIndex(i, j));
}

}  // namespace deformplan
