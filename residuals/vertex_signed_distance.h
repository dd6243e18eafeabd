// The signed distance from one body vertex to the static environment, with its gradient in p:
// shared by the terms that penalize a vertex's distance (C_ENV, obstacle collision).
#ifndef DEFORMPLAN_RESIDUALS_VERTEX_SIGNED_DISTANCE_H_
#define DEFORMPLAN_RESIDUALS_VERTEX_SIGNED_DISTANCE_H_

#include <limits>

#include <Eigen/Core>

#include "core/world/environment.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// d(v_j(p)) and, when `gradient` is non-null, ∂d/∂p = nᵀ ∂v_j/∂p (1 × n, n the environment's
// unit normal at the closest point). Returns false when the environment has no feature within
// `max_distance` of the vertex (points inside a solid are always found).
bool VertexSignedDistance(const ReducedModel& model, const Environment& environment,
                          const double* p, int vertex, double* distance,
                          Eigen::RowVectorXd* gradient,
                          double max_distance = std::numeric_limits<double>::infinity());

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_VERTEX_SIGNED_DISTANCE_H_
