// The parts of the TetGen path that do not need TetGen: option checks and the topology gate.
#include "core/mesh/tetgen_tetrahedralizer.h"

#include <cmath>

#include "core/mesh/mesh_topology.h"

namespace deformplan {

bool TetGenOptions::IsValid(std::string* why) const {
  if (!(max_radius_edge_ratio == 0 ||
        (max_radius_edge_ratio >= 1.0 && std::isfinite(max_radius_edge_ratio)))) {
    *why = "TetGenOptions.max_radius_edge_ratio = " + std::to_string(max_radius_edge_ratio) +
           " must be 0 (off) or a finite value >= 1";
    return false;
  }
  if (!(max_volume >= 0 && std::isfinite(max_volume))) {
    *why = "TetGenOptions.max_volume = " + std::to_string(max_volume) +
           " must be finite and >= 0 (0: unbounded)";
    return false;
  }
  return true;
}

Status CheckClosedManifold(const SurfaceMesh& surface) {
  for (int f = 0; f < surface.num_triangles(); ++f) {
    for (int c = 0; c < 3; ++c) {
      if (surface.triangles(c, f) == surface.triangles((c + 1) % 3, f)) {
        return Status::Error("surface triangle " + std::to_string(f) + " repeats vertex " +
                             std::to_string(surface.triangles(c, f)));
      }
    }
  }
  const MeshTopology topology = ComputeMeshTopology(surface);
  if (topology.num_boundary_edges > 0) {
    return Status::Error("surface is open: " + std::to_string(topology.num_boundary_edges) +
                         " edges have one face");
  }
  if (topology.num_nonmanifold_edges > 0) {
    return Status::Error(
        "surface is not manifold: " + std::to_string(topology.num_nonmanifold_edges) +
        " edges have three or more faces");
  }
  if (topology.num_misoriented_edges > 0) {
    return Status::Error(
        "surface is not consistently oriented: " + std::to_string(topology.num_misoriented_edges) +
        " edges are traversed the same way by both faces");
  }
  return Status::Ok();
}

}  // namespace deformplan
