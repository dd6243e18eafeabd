#include "core/model/cached_reduced_model.h"

namespace deformplan {

void CachedReducedModel::EvaluateVertices(const Eigen::VectorXd& p,
                                          const std::vector<int>& vertices,
                                          Derivatives derivatives, VertexEvaluation* out) const {
  if (!cache_.EvaluateVertices(p, vertices, derivatives, out))
    cache_.model().EvaluateVertices(p, vertices, derivatives, out);
}

double CachedReducedModel::Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                                     Eigen::MatrixXd* hessian) const {
  double potential = 0;
  if (cache_.Potential(p, &potential, gradient, hessian)) return potential;
  return cache_.model().Potential(p, gradient, hessian);
}

}  // namespace deformplan
