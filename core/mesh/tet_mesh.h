// A volumetric mesh of linear tetrahedra, optionally carrying an embedded render surface.
#ifndef DEFORMPLAN_CORE_MESH_TET_MESH_H_
#define DEFORMPLAN_CORE_MESH_TET_MESH_H_

#include <Eigen/Core>

#include "core/mesh/surface_mesh.h"

namespace deformplan {

// The render surface bound to a tet mesh: each render vertex is a barycentric combination of
// the four corners of one tetrahedron, so it moves with the body.
struct SurfaceEmbedding {
  SurfaceMesh surface;           // The user's mesh at rest (same units as the tet mesh).
  Eigen::VectorXi tet;           // V_s: index of the tetrahedron holding each render vertex.
  Eigen::Matrix4Xd barycentric;  // 4 × V_s: weights of that tet's corners; sum to 1.
};

struct TetMesh {
  Eigen::Matrix3Xd rest;  // 3 × V rest positions, meters.
  Eigen::Matrix4Xi tets;  // 4 × E corner indices, positively oriented (det(x1-x0, x2-x0, x3-x0) > 0).

  int num_vertices() const { return static_cast<int>(rest.cols()); }
  int num_tets() const { return static_cast<int>(tets.cols()); }
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_TET_MESH_H_
