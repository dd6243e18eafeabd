#include "residuals/vertex_signed_distance.h"

#include <cmath>
#include <vector>

namespace deformplan {

bool VertexSignedDistance(const ReducedModel& model, const Environment& environment,
                          const double* p, int vertex, double* distance,
                          Eigen::RowVectorXd* gradient, double max_distance) {
  // Per-thread scratch: the collision terms call this once per candidate and frame, and
  // reused storage keeps those calls free of allocations.
  struct Scratch {
    Eigen::VectorXd point;
    std::vector<int> vertex{0};
    VertexEvaluation eval;
  };
  thread_local Scratch scratch;
  scratch.point = Eigen::Map<const Eigen::VectorXd>(p, model.dof());
  scratch.vertex[0] = vertex;
  VertexEvaluation& eval = scratch.eval;
  // With a finite reach most vertices are beyond it (a collision hinge's candidates): their
  // position alone decides, and only a vertex within reach costs its Jacobian (the frame cache
  // then needs positions only for the far ones, see PlanObjective).
  const bool position_first = gradient != nullptr && std::isfinite(max_distance);
  model.EvaluateVertices(scratch.point, scratch.vertex,
                         gradient != nullptr && !position_first ? Derivatives::kFirst
                                                                : Derivatives::kNone,
                         &eval);
  const std::optional<EnvironmentPoint> nearest =
      environment.Query(eval.positions.col(0), max_distance);
  if (!nearest) return false;
  *distance = nearest->signed_distance;
  if (gradient == nullptr) return true;
  if (position_first)
    model.EvaluateVertices(scratch.point, scratch.vertex, Derivatives::kFirst, &eval);
  *gradient = nearest->normal.transpose() * eval.jacobians[0];
  return true;
}

}  // namespace deformplan
