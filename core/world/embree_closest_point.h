// Closest-triangle search over a committed Embree scene, exact in double precision.
#ifndef DEFORMPLAN_CORE_WORLD_EMBREE_CLOSEST_POINT_H_
#define DEFORMPLAN_CORE_WORLD_EMBREE_CLOSEST_POINT_H_

#include <functional>
#include <vector>

#include <Eigen/Core>
#include <embree3/rtcore.h>

#include "core/mesh/surface_mesh.h"
#include "core/math/triangle_distance.h"

namespace deformplan {

struct ClosestTriangle {
  int geometry = -1;  // Embree geometry id (= index into the meshes argument); -1 if none found.
  int triangle = -1;  // Triangle index within that geometry.
  TriangleClosestPoint closest;
};

// Decides whether triangle `triangle` of geometry `geometry` takes part in a query.
using TriangleFilter = std::function<bool(int geometry, int triangle)>;

// The triangle closest to x among those within `radius` (may be +∞). Embree's float BVH only
// culls; candidates are measured in double against `meshes[geometry_id]`, whose vertices must
// match the geometry Embree holds. `accept` (may be empty) rejects triangles, e.g. a vertex's
// own neighbourhood. Thread-safe for concurrent calls on one committed scene.
ClosestTriangle FindClosestTriangle(RTCScene scene, const std::vector<const SurfaceMesh*>& meshes,
                                    const Eigen::Vector3d& x, double radius,
                                    const TriangleFilter& accept = {});

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_EMBREE_CLOSEST_POINT_H_
