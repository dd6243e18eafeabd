#include "core/mesh/mesh_topology.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

namespace deformplan {
namespace {

// Union-find over vertex indices with path halving.
class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int Find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void Union(int a, int b) { parent_[Find(a)] = Find(b); }

 private:
  std::vector<int> parent_;
};

// A directed edge as it appears in a triangle, keyed by its sorted endpoints so that both
// directions of one undirected edge sort next to each other.
struct HalfEdge {
  int lo;
  int hi;
  bool forward;  // True if the triangle walks lo -> hi.
  bool operator<(const HalfEdge& o) const { return std::tie(lo, hi) < std::tie(o.lo, o.hi); }
};

}  // namespace

MeshTopology ComputeMeshTopology(const SurfaceMesh& mesh) {
  MeshTopology t;
  t.num_vertices = mesh.num_vertices();
  t.num_triangles = mesh.num_triangles();
  if (t.num_vertices > 0) {
    t.bbox_min = mesh.vertices.rowwise().minCoeff();
    t.bbox_max = mesh.vertices.rowwise().maxCoeff();
  }

  std::vector<HalfEdge> half_edges;
  half_edges.reserve(3 * static_cast<size_t>(t.num_triangles));
  DisjointSets sets(t.num_vertices);
  std::vector<bool> referenced(t.num_vertices, false);
  for (int f = 0; f < t.num_triangles; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(k, f), b = mesh.triangles((k + 1) % 3, f);
      CHECK(a >= 0 && a < t.num_vertices) << "triangle " << f << " has vertex index " << a;
      half_edges.push_back({std::min(a, b), std::max(a, b), a < b});
      sets.Union(a, b);
      referenced[a] = true;
    }
  }

  std::sort(half_edges.begin(), half_edges.end());
  for (size_t begin = 0; begin < half_edges.size();) {
    size_t end = begin + 1;
    while (end < half_edges.size() && !(half_edges[begin] < half_edges[end])) ++end;
    const size_t valence = end - begin;
    ++t.num_edges;
    if (valence == 1) ++t.num_boundary_edges;
    if (valence >= 3) ++t.num_nonmanifold_edges;
    if (valence == 2 && half_edges[begin].forward == half_edges[begin + 1].forward) {
      ++t.num_misoriented_edges;
    }
    begin = end;
  }

  for (int v = 0; v < t.num_vertices; ++v) {
    if (referenced[v] && sets.Find(v) == v) ++t.num_components;
  }

  t.closed = t.num_triangles > 0 && t.num_boundary_edges == 0 && t.num_nonmanifold_edges == 0;
  if (t.closed) {
    // Divergence theorem with tetrahedra to the bbox centre (not the origin) to keep the
    // terms small and the sum accurate for meshes far from the origin.
    const Eigen::Vector3d centre = 0.5 * (t.bbox_min + t.bbox_max);
    double six_volume = 0;
    for (int f = 0; f < t.num_triangles; ++f) {
      const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, f)) - centre;
      const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, f)) - centre;
      const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, f)) - centre;
      six_volume += a.dot(b.cross(c));
    }
    t.signed_volume = six_volume / 6.0;
  }
  return t;
}

std::string MeshTopologySummary(const MeshTopology& t) {
  std::ostringstream out;
  out << "vertices " << t.num_vertices << ", triangles " << t.num_triangles << ", edges "
      << t.num_edges << "\n"
      << "bounding box [" << t.bbox_min.transpose() << "] .. [" << t.bbox_max.transpose()
      << "], diagonal " << t.bbox_diagonal() << " m\n"
      << "boundary edges " << t.num_boundary_edges << ", non-manifold edges "
      << t.num_nonmanifold_edges << ", mis-oriented edges " << t.num_misoriented_edges << "\n"
      << "connected components " << t.num_components << "\n"
      << (t.closed ? "closed" : "open");
  if (t.signed_volume) out << ", enclosed volume " << *t.signed_volume << " m^3";
  out << "\n";
  return out.str();
}

}  // namespace deformplan
