// The parts of the TetGen path that do not need TetGen: option checks and the topology gate.
#include "core/tetgen_tetrahedralizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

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
  // Directed edges as (smaller corner, larger corner, +1 if stored ascending else −1).
  std::vector<std::array<int, 3>> edges;
  edges.reserve(3 * surface.num_triangles());
  for (int f = 0; f < surface.num_triangles(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int a = surface.triangles(c, f), b = surface.triangles((c + 1) % 3, f);
      if (a == b) {
        return Status::Error("surface triangle " + std::to_string(f) + " repeats vertex " +
                             std::to_string(a));
      }
      edges.push_back({std::min(a, b), std::max(a, b), a < b ? 1 : -1});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t begin = 0; begin < edges.size();) {
    size_t end = begin;
    while (end < edges.size() && edges[end][0] == edges[begin][0] &&
           edges[end][1] == edges[begin][1])
      ++end;
    const std::string edge =
        "(" + std::to_string(edges[begin][0]) + ", " + std::to_string(edges[begin][1]) + ")";
    if (end - begin == 1) return Status::Error("surface is open: edge " + edge + " has one face");
    if (end - begin > 2) {
      return Status::Error("surface is not manifold: edge " + edge + " has " +
                           std::to_string(end - begin) + " faces");
    }
    if (edges[begin][2] == edges[begin + 1][2]) {
      return Status::Error("surface is not consistently oriented at edge " + edge);
    }
    begin = end;
  }
  return Status::Ok();
}

}  // namespace deformplan
