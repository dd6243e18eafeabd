// A closed sphere of our own, for rolling scenes: a latitude/longitude (UV) sphere centred on
// the origin, every vertex at distance `radius`. `rings` latitude circles between the two pole
// vertices (on ±z), `segments` vertices each; the pole caps are fans. Triangles wind
// counter-clockwise seen from outside; the surface is closed, manifold and convex, so the
// voxel and TetGen tetrahedralizers accept it.
#ifndef DEFORMPLAN_CORE_MESH_SPHERE_SURFACE_H_
#define DEFORMPLAN_CORE_MESH_SPHERE_SURFACE_H_

#include <string>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

// The upper bound of SphereSurfaceOptions' rings and segments (int indices stay far from
// overflow).
inline constexpr int kMaxSphereRings = 4096;

struct SphereSurfaceOptions {
  double radius = 0.15;  // m; > 0.
  int rings = 12;        // Latitude circles between the poles; in [1, 4096].
  int segments = 24;     // Vertices per latitude circle; in [3, 4096].

  bool IsValid(std::string* why) const;
};

// rings · segments + 2 vertices, 2 · rings · segments triangles. Error on invalid options.
StatusOr<SurfaceMesh> MakeSphereSurface(const SphereSurfaceOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_SPHERE_SURFACE_H_
