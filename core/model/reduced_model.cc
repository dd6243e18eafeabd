#include "core/model/reduced_model.h"

#include <glog/logging.h>

namespace deformplan {

void ReducedModel::ContractVertexHessians(const Eigen::VectorXd& p,
                                          const std::vector<int>& vertices,
                                          const Eigen::Matrix3Xd& weights,
                                          Eigen::MatrixXd* out) const {
  CHECK_EQ(weights.cols(), static_cast<Eigen::Index>(vertices.size()));
  const int n = dof();
  VertexEvaluation eval;
  EvaluateVertices(p, vertices, Derivatives::kFirstAndSecond, &eval);
  out->setZero(n, n);
  for (size_t k = 0; k < vertices.size(); ++k)
    for (int a = 0; a < 3; ++a) *out += weights(a, k) * eval.hessians[k].middleRows(a * n, n);
}

}  // namespace deformplan
