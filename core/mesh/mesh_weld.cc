#include "core/mesh/mesh_weld.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

namespace deformplan {
namespace {

// Spatial hash of points on a grid of cells one tolerance wide: any point within the tolerance
// of a query lies in the query's cell or one of its 26 neighbours.
class PointGrid {
 public:
  PointGrid(const Eigen::Vector3d& origin, double cell) : origin_(origin), cell_(cell) {}

  // Index of a stored point within `tolerance` of `p`, or -1.
  int FindNear(const Eigen::Vector3d& p, double tolerance,
               const std::vector<Eigen::Vector3d>& points) const {
    const Eigen::Vector3i c = CellOf(p);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (int i : it->second) {
            if ((points[i] - p).norm() <= tolerance) return i;
          }
        }
    return -1;
  }
  void Insert(const Eigen::Vector3d& p, int index) { cells_[Key(CellOf(p))].push_back(index); }

 private:
  Eigen::Vector3i CellOf(const Eigen::Vector3d& p) const {
    return ((p - origin_) / cell_).array().floor().cast<int>();
  }
  // 21 bits per axis. With relative_tolerance >= 1e-9 cell coordinates fit an int; keys of
  // cells more than 2^21 apart may collide, which only adds candidates that FindNear rejects.
  static uint64_t Key(const Eigen::Vector3i& c) {
    auto part = [](int v) { return static_cast<uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return part(c.x()) | (part(c.y()) << 21) | (part(c.z()) << 42);
  }

  Eigen::Vector3d origin_;
  double cell_;
  std::unordered_map<uint64_t, std::vector<int>> cells_;
};

}  // namespace

bool WeldOptions::IsValid(std::string* why) const {
  // The lower bound keeps grid cell coordinates (diagonal / tolerance) within an int.
  if (!(relative_tolerance >= 1e-9 && relative_tolerance < 0.1)) {
    std::ostringstream out;
    out << "WeldOptions.relative_tolerance must be in [1e-9, 0.1), got " << relative_tolerance;
    *why = out.str();
    return false;
  }
  return true;
}

WeldReport WeldVertices(const WeldOptions& options, SurfaceMesh* mesh,
                        std::vector<int>* source_triangles) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  WeldReport report;
  const int num_input = mesh->num_vertices();
  if (num_input == 0) {
    report.num_repeated_index_triangles = mesh->num_triangles();
    mesh->triangles.resize(3, 0);
    if (source_triangles != nullptr) source_triangles->clear();
    return report;
  }
  const Eigen::Vector3d lo = mesh->vertices.rowwise().minCoeff();
  const double diagonal = (mesh->vertices.rowwise().maxCoeff() - lo).norm();
  const double tolerance = options.relative_tolerance * diagonal;
  report.absolute_tolerance = tolerance;

  // Merge: welded[i] is the new index of input vertex i.
  std::vector<Eigen::Vector3d> kept;
  std::vector<int> welded(num_input);
  // A zero-size body (all vertices equal) still needs a non-zero cell width.
  PointGrid grid(lo, tolerance > 0 ? tolerance : 1.0);
  for (int i = 0; i < num_input; ++i) {
    const Eigen::Vector3d p = mesh->vertices.col(i);
    const int near = grid.FindNear(p, tolerance, kept);
    if (near >= 0) {
      welded[i] = near;
      ++report.num_merged_vertices;
    } else {
      welded[i] = static_cast<int>(kept.size());
      grid.Insert(p, welded[i]);
      kept.push_back(p);
    }
  }

  // Drop degenerate triangles, then renumber the vertices still in use.
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(mesh->num_triangles());
  std::vector<int> sources;
  for (int f = 0; f < mesh->num_triangles(); ++f) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh->triangles(k, f);
      CHECK(v >= 0 && v < num_input) << "triangle " << f << " has vertex index " << v;
      t[k] = welded[v];
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++report.num_repeated_index_triangles;
      continue;
    }
    // Height over the longest side = twice the area / that side's length.
    const Eigen::Vector3d ab = kept[t[1]] - kept[t[0]], ac = kept[t[2]] - kept[t[0]];
    const double longest = std::max({ab.norm(), ac.norm(), (ac - ab).norm()});
    if (ab.cross(ac).norm() <= tolerance * longest) {
      ++report.num_zero_area_triangles;
      continue;
    }
    faces.push_back(t);
    sources.push_back(f);
  }

  // Renumber the used vertices in first-seen order, so a clean input comes back unchanged.
  std::vector<bool> used(kept.size(), false);
  for (const Eigen::Vector3i& t : faces) used[t[0]] = used[t[1]] = used[t[2]] = true;
  std::vector<int> renumber(kept.size(), -1);
  int num_used = 0;
  for (size_t v = 0; v < kept.size(); ++v) {
    if (used[v]) renumber[v] = num_used++;
  }
  report.num_unreferenced_vertices = static_cast<int>(kept.size()) - num_used;

  mesh->vertices.resize(3, num_used);
  for (size_t v = 0; v < kept.size(); ++v) {
    if (used[v]) mesh->vertices.col(renumber[v]) = kept[v];
  }
  mesh->triangles.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) mesh->triangles(k, f) = renumber[faces[f][k]];
  }
  if (source_triangles != nullptr) *source_triangles = std::move(sources);
  return report;
}

}  // namespace deformplan
