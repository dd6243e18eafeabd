#include "core/world/ground_placement.h"

#include <numeric>
#include <vector>

#include <glog/logging.h>

namespace deformplan {

Eigen::VectorXd RestOnGround(const ReducedModel& model, const Eigen::VectorXd& p,
                             const GroundPlane& ground, double gap) {
  CHECK_EQ(p.size(), model.dof());
  CHECK_GT(ground.normal.norm(), 0);
  std::vector<int> all(model.num_vertices());
  std::iota(all.begin(), all.end(), 0);
  VertexEvaluation vertices;
  model.EvaluateVertices(p, all, Derivatives::kNone, &vertices);
  const double length = ground.normal.norm();
  const Eigen::Vector3d n = ground.normal / length;
  const double lowest = (n.transpose() * vertices.positions).minCoeff();
  // v_j = R(w) x̂_j(u) + c: moving c moves every vertex by the same amount.
  Eigen::VectorXd placed = p;
  placed.segment<3>(model.layout().c()) += (ground.height / length + gap - lowest) * n;
  return placed;
}

}  // namespace deformplan
