// Structured tetrahedral meshes of boxes: test fixtures and the voxel path's building block.
#ifndef DEFORMPLAN_CORE_MESH_BOX_TET_MESH_H_
#define DEFORMPLAN_CORE_MESH_BOX_TET_MESH_H_

#include <Eigen/Core>

#include "core/mesh/tet_mesh.h"

namespace deformplan {

// Corner offsets (in cells, each 0 or 1 per axis) of the six tetrahedra of the Freudenthal
// (Kuhn) split of a unit cube: every tet contains the main diagonal (0,0,0)-(1,1,1), so
// neighbouring cubes split the same way share faces and the mesh is conforming.
// kCubeTets[t][k] is the index (x + 2y + 4z) of corner k of tet t, positively oriented.
extern const int kCubeTets[6][4];

// A box [0, size.x] × [0, size.y] × [0, size.z] (shifted by `origin`) cut into
// cells.x × cells.y × cells.z cubes of six tetrahedra each. Vertices are numbered
// x fastest, then y, then z: index = i + (nx+1) (j + (ny+1) k).
TetMesh MakeBoxTetMesh(const Eigen::Vector3i& cells, const Eigen::Vector3d& size,
                       const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_BOX_TET_MESH_H_
