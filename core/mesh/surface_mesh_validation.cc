#include "core/mesh/surface_mesh_validation.h"

#include <string>

namespace deformplan {

Status ValidateSurfaceMesh(const SurfaceMesh& surface) {
  if (surface.num_triangles() == 0) return Status::Error("SurfaceMesh.triangles is empty");
  for (int v = 0; v < surface.num_vertices(); ++v) {
    if (!surface.vertices.col(v).allFinite()) {
      return Status::Error("SurfaceMesh.vertices column " + std::to_string(v) + " is not finite");
    }
  }
  for (int f = 0; f < surface.num_triangles(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int v = surface.triangles(c, f);
      if (v < 0 || v >= surface.num_vertices()) {
        return Status::Error("SurfaceMesh.triangles(" + std::to_string(c) + ", " +
                             std::to_string(f) + ") = " + std::to_string(v) + " is outside [0, " +
                             std::to_string(surface.num_vertices()) + ")");
      }
    }
  }
  return Status::Ok();
}

}  // namespace deformplan
