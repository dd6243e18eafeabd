#include "solvers/obstacle_clearance.h"

#include <algorithm>
#include <limits>
#include <utility>

#include <glog/logging.h>

namespace deformplan {

std::optional<double> MinObstacleClearance(const PlanProblem& plan, const Trajectory& frames) {
  if (plan.environment == nullptr || plan.environment->num_meshes() == 0) return std::nullopt;
  // The obstacles alone, without the ground (the body rests on that): their world meshes with
  // the identity pose.
  std::vector<StaticMesh> meshes;
  for (int k = 0; k < plan.environment->num_meshes(); ++k)
    meshes.push_back({plan.environment->world_mesh(k), MeshPose()});
  StatusOr<Environment> obstacles = Environment::Create(std::nullopt, std::move(meshes));
  CHECK(obstacles.ok()) << obstacles.status().message();  // The same meshes made the plan's.
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < frames.cols(); ++i) {
    VertexEvaluation eval;
    plan.model->EvaluateVertices(frames.col(i), plan.contact_candidates, Derivatives::kNone, &eval);
    for (int k = 0; k < eval.positions.cols(); ++k)
      lowest = std::min(lowest, obstacles.value().SignedDistance(eval.positions.col(k)));
  }
  return lowest;
}

}  // namespace deformplan
