#include "core/world/embree_closest_point.h"

#include <cmath>
#include <limits>

namespace deformplan {
namespace {

// Slack added to the float cull radius so that float rounding of the query point and of the
// BVH bounds (both ~1e-7 relative to the coordinates) never culls the true closest triangle.
constexpr double kRadiusSlackRelative = 1e-5;
constexpr double kCoordinateSlack = 1e-6;

float CullRadius(double distance, double coordinate_slack) {
  if (!std::isfinite(distance)) return std::numeric_limits<float>::infinity();
  return static_cast<float>(distance * (1 + kRadiusSlackRelative) + coordinate_slack);
}

struct SearchState {
  const std::vector<const SurfaceMesh*>* meshes;
  const TriangleFilter* accept;
  Eigen::Vector3d x;
  double coordinate_slack;
  double best_squared;
  ClosestTriangle best;
};

bool VisitCandidate(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<SearchState*>(args->userPtr);
  const int geometry = static_cast<int>(args->geomID);
  const int triangle = static_cast<int>(args->primID);
  if (*state->accept && !(*state->accept)(geometry, triangle)) return false;
  const SurfaceMesh& mesh = *(*state->meshes)[geometry];
  const Eigen::Vector3i corners = mesh.triangles.col(triangle);
  const TriangleClosestPoint c =
      ClosestPointOnTriangle(state->x, mesh.vertices.col(corners[0]),
                             mesh.vertices.col(corners[1]), mesh.vertices.col(corners[2]));
  if (c.squared_distance >= state->best_squared) return false;
  state->best_squared = c.squared_distance;
  state->best.geometry = geometry;
  state->best.triangle = triangle;
  state->best.closest = c;
  args->query->radius = CullRadius(std::sqrt(c.squared_distance), state->coordinate_slack);
  return true;  // The radius shrank: Embree may cull more.
}

}  // namespace

ClosestTriangle FindClosestTriangle(RTCScene scene, const std::vector<const SurfaceMesh*>& meshes,
                                    const Eigen::Vector3d& x, double radius,
                                    const TriangleFilter& accept) {
  const double slack = kCoordinateSlack * (1 + x.lpNorm<Eigen::Infinity>());
  SearchState state{&meshes, &accept, x, slack, radius * radius, ClosestTriangle()};
  if (std::isinf(radius)) state.best_squared = std::numeric_limits<double>::infinity();
  RTCPointQuery query;
  query.x = static_cast<float>(x.x());
  query.y = static_cast<float>(x.y());
  query.z = static_cast<float>(x.z());
  query.time = 0.f;
  query.radius = CullRadius(radius, slack);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene, &query, &context, &VisitCandidate, &state);
  return state.best;
}

}  // namespace deformplan
