#include "solvers/modal_scale.h"

#include <numeric>
#include <vector>

#include <glog/logging.h>

namespace deformplan {

ModalScales ComputeModalScales(const ReducedModel& model, const Eigen::VectorXd& p) {
  const int r = model.num_modes();
  CHECK_EQ(p.size(), model.dof());
  std::vector<int> vertices(model.num_vertices());
  std::iota(vertices.begin(), vertices.end(), 0);
  VertexEvaluation evaluation;
  model.EvaluateVertices(p, vertices, Derivatives::kFirst, &evaluation);
  Eigen::VectorXd modal_mass = Eigen::VectorXd::Zero(r);
  const Eigen::VectorXd& masses = model.vertex_masses();
  for (int j = 0; j < model.num_vertices(); ++j)
    modal_mass += masses[j] * evaluation.jacobians[j].leftCols(r).colwise().squaredNorm().transpose();
  Eigen::MatrixXd hessian;
  model.Potential(p, nullptr, &hessian);
  ModalScales scales;
  scales.displacement = (modal_mass / model.total_mass()).cwiseSqrt();
  scales.stiffness = hessian.diagonal().head(r);
  scales.frequency = scales.stiffness.cwiseQuotient(modal_mass).cwiseSqrt();
  return scales;
}

}  // namespace deformplan
