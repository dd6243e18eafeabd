// Wavefront OBJ text of a SurfaceMesh ("v x y z" and 1-based "f a b c" lines), for meshes the
// project generates itself (tools/deformplan_make_fish). Reading goes through assimp
// (core/mesh/mesh_import.h) like every other mesh.
#ifndef DEFORMPLAN_CORE_MESH_SURFACE_OBJ_H_
#define DEFORMPLAN_CORE_MESH_SURFACE_OBJ_H_

#include <Eigen/Core>
#include <string>

#include "core/mesh/surface_mesh.h"

namespace deformplan {

// `header` lines are written first, each prefixed by "# ". Coordinates with 9 significant
// digits (sub-micrometre for meshes of metres). With `normals` (3 × V, one per vertex) the
// file also has "vn" lines and faces "f a//a b//b c//c".
std::string SurfaceMeshToObj(const SurfaceMesh& mesh, const std::string& header,
                             const Eigen::Matrix3Xd* normals = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_SURFACE_OBJ_H_
