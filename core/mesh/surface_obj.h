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

// Texture coordinates for SurfaceMeshToObj: "vt" lines of `uvs` (2 × U) and, per triangle
// corner, its UV's index (`corners`, 3 × F like the mesh's triangles), so faces read
// "f a/ta/a …" (or "f a/ta …" without normals).
struct ObjUvs {
  const Eigen::Matrix2Xd* uvs = nullptr;
  const Eigen::Matrix3Xi* corners = nullptr;
};
std::string SurfaceMeshToObj(const SurfaceMesh& mesh, const std::string& header,
                             const Eigen::Matrix3Xd* normals, const ObjUvs& uvs);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_SURFACE_OBJ_H_
