// The static environment: a ground half-space and rigid obstacle / terrain meshes, answering
// closest-point, distance, signed-distance and normal queries through one Embree 3 scene.
#ifndef DEFORMPLAN_CORE_WORLD_ENVIRONMENT_H_
#define DEFORMPLAN_CORE_WORLD_ENVIRONMENT_H_

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

// Placement of a mesh in the world: x_world = R(rotation) · (scale ⊙ x_mesh) + translation.
struct MeshPose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // m.
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     // Rotation vector (axis · angle), rad.
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();        // Per-axis factors, all > 0.

  Eigen::Matrix3Xd Apply(const Eigen::Matrix3Xd& points) const;  // 3 × N → 3 × N.
};

// The solid half-space {x : nᵀx ≤ height} below the plane {x : nᵀx = height}.
struct GroundPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // Outward (up) direction; non-zero, any length.
  double height = 0.0;                                // Offset along the unit normal, m.
};

// A static solid: a closed, consistently oriented triangle mesh (obstacle or terrain slab).
struct StaticMesh {
  SurfaceMesh mesh;  // In its own frame; triangles counter-clockwise seen from outside.
  MeshPose pose;
};

// The answer to one environment query.
struct EnvironmentPoint {
  Eigen::Vector3d closest_point;  // Closest point on the environment's boundary, m.
  double signed_distance = 0;     // Distance to it; negative inside a solid, m.
  Eigen::Vector3d normal;         // Unit outward normal of the environment at closest_point.
  int mesh = -1;                  // Index of the StaticMesh hit, or -1 for the ground plane.
  int triangle = -1;              // Triangle index in that mesh, or -1 for the ground plane.
};

// Immutable after Create; every query is const and safe to call from many threads at once.
//
// The signed distance of the union of the solids is the smallest of their signed distances.
// Meshes decide inside/outside by ray parity votes (three fixed directions, majority), so they
// must be closed; overlapping meshes are fine (inside any ⇒ inside). The normal is the unit
// gradient of the signed distance, ±(x − closest)/|x − closest|, which for points on the
// surface falls back to the closest triangle's face normal.
class Environment {
 public:
  // Fails, naming the mesh index and the value, on a zero ground normal, a non-positive scale,
  // an empty mesh, an out-of-range triangle index or a non-finite vertex.
  static StatusOr<Environment> Create(std::optional<GroundPlane> ground,
                                      std::vector<StaticMesh> meshes);

  Environment(Environment&&);
  Environment& operator=(Environment&&);
  ~Environment();

  // The environment feature closest to x, or nullopt when the environment is empty or x's
  // signed distance exceeds max_distance (points inside a solid are always reported). A finite
  // max_distance lets the BVH cull: this is the cheap "is it within ε" query.
  std::optional<EnvironmentPoint> Query(
      const Eigen::Vector3d& x,
      double max_distance = std::numeric_limits<double>::infinity()) const;

  // Signed distance to the environment (+∞ if empty), m.
  double SignedDistance(const Eigen::Vector3d& x) const;
  // True when x lies inside a solid (below the ground or inside a mesh).
  bool IsInside(const Eigen::Vector3d& x) const;

  bool has_ground() const { return ground_.has_value(); }
  const std::optional<GroundPlane>& ground() const { return ground_; }  // Unit normal.
  int num_meshes() const { return static_cast<int>(meshes_.size()); }
  // Meshes in world coordinates (poses applied).
  const SurfaceMesh& world_mesh(int k) const { return meshes_[k]; }

 private:
  struct EmbreeState;  // Device, scene and float vertex buffers; pinned on the heap.

  Environment() = default;
  std::optional<EnvironmentPoint> QueryMeshes(const Eigen::Vector3d& x, double max_distance) const;
  bool InsideMeshes(const Eigen::Vector3d& x) const;

  std::optional<GroundPlane> ground_;  // Normal stored unit length.
  std::vector<SurfaceMesh> meshes_;    // World coordinates, double precision for exact distances.
  std::unique_ptr<EmbreeState> embree_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_ENVIRONMENT_H_
