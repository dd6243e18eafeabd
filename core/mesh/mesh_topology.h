// Topology and size facts about a triangle surface: what a user needs to know before the mesh
// can be tetrahedralized (closed? one piece? how big?).
#ifndef DEFORMPLAN_CORE_MESH_MESH_TOPOLOGY_H_
#define DEFORMPLAN_CORE_MESH_MESH_TOPOLOGY_H_

#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/mesh/surface_mesh.h"

namespace deformplan {

// Edges are undirected vertex pairs; an edge's valence is the number of triangles using it.
struct MeshTopology {
  int num_vertices = 0;
  int num_triangles = 0;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  // Component-wise minimum of the vertices.
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();  // Component-wise maximum of the vertices.
  int num_edges = 0;                                   // Distinct undirected edges.
  int num_boundary_edges = 0;                          // Edges used by exactly one triangle.
  int num_nonmanifold_edges = 0;                       // Edges used by three or more triangles.
  // Manifold edges (valence 2) whose two triangles traverse them in the same direction, i.e.
  // neighbours with inconsistent winding.
  int num_misoriented_edges = 0;
  // Connected components of triangles that share a vertex; unreferenced vertices count as none.
  int num_components = 0;
  // No boundary and no non-manifold edges: the surface bounds a volume.
  bool closed = false;
  // Enclosed volume (sum of signed tetrahedra to the origin); positive for outward winding.
  // Set only when `closed`, since for an open surface the sum depends on the origin.
  std::optional<double> signed_volume;

  double bbox_diagonal() const { return (bbox_max - bbox_min).norm(); }
};

// Computes the facts above. CHECKs that every triangle index is a valid vertex.
MeshTopology ComputeMeshTopology(const SurfaceMesh& mesh);

// One line per fact, e.g. "vertices 8, triangles 12, ...", for logs and tool output.
std::string MeshTopologySummary(const MeshTopology& topology);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_MESH_TOPOLOGY_H_
