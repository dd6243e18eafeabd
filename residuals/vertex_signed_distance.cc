#include "residuals/vertex_signed_distance.h"

namespace deformplan {

bool VertexSignedDistance(const ReducedModel& model, const Environment& environment,
                          const double* p, int vertex, double* distance,
                          Eigen::RowVectorXd* gradient, double max_distance) {
  VertexEvaluation eval;
  model.EvaluateVertices(Eigen::Map<const Eigen::VectorXd>(p, model.dof()), {vertex},
                         gradient != nullptr ? Derivatives::kFirst : Derivatives::kNone, &eval);
  const std::optional<EnvironmentPoint> nearest =
      environment.Query(eval.positions.col(0), max_distance);
  if (!nearest) return false;
  *distance = nearest->signed_distance;
  if (gradient != nullptr) *gradient = nearest->normal.transpose() * eval.jacobians[0];
  return true;
}

}  // namespace deformplan
