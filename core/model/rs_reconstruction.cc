#include "core/model/rs_reconstruction.h"

#include <glog/logging.h>

#include "core/model/rs_coordinates.h"

namespace deformplan {

Eigen::MatrixXd RsReconstruction::ContractShapeHessians(const Eigen::VectorXd& u,
                                                        const std::vector<int>& vertices,
                                                        const Eigen::Matrix3Xd& weights) const {
  CHECK_EQ(weights.cols(), static_cast<Eigen::Index>(vertices.size()));
  const int r = num_modes();
  BodyShape shape;
  EvaluateShape(u, vertices, Derivatives::kFirstAndSecond, &shape);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(r, r);
  for (size_t k = 0; k < vertices.size(); ++k)
    for (int a = 0; a < 3; ++a) out += weights(a, k) * shape.hessians[k].middleRows(a * r, r);
  return out;
}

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
