// Texture coordinates of the user's render mesh on the exported animation (issue 14: "with
// its normals and UVs where the input has them"). The body file keeps no UVs, so an export
// re-reads the mesh file with MeshImportOptions::keep_uvs and lines its weld up with the
// body's render surface; glTF and OBJ then need one vertex per (surface vertex, UV) pair,
// since a UV seam gives a vertex two UVs.
#ifndef DEFORMPLAN_CORE_EXPORT_SURFACE_UVS_H_
#define DEFORMPLAN_CORE_EXPORT_SURFACE_UVS_H_

#include <Eigen/Core>
#include <vector>

#include "core/base/status.h"
#include "core/export/surface_animation.h"
#include "core/mesh/mesh_import.h"

namespace deformplan {

// Sets animation->corner_uvs from `source` (the same mesh file imported with keep_uvs). The
// two welds must agree: the same triangles over the same vertices, in the same order, with
// positions equal after normalizing each to its bounding box (the body may have been scaled
// to body.size and moved). Fails, saying what differs, when they do not or when the file has
// no UVs; the animation is then left unchanged.
Status AttachCornerUvs(const ImportedMesh& source, SurfaceAnimation* animation);

// The render surface split at UV seams: one output vertex per distinct (surface vertex, UV)
// pair, in first-seen corner order.
struct UvSeamSplit {
  std::vector<int> surface_vertex;  // U: the surface vertex each output vertex copies.
  Eigen::Matrix2Xd uvs;             // 2 × U.
  Eigen::Matrix3Xi triangles;       // 3 × F into the U output vertices.
};
// `corner_uvs` is 2 × 3F for `triangles` (3 × F), as SurfaceAnimation::corner_uvs.
UvSeamSplit SplitAtUvSeams(const Eigen::Matrix3Xi& triangles, const Eigen::Matrix2Xd& corner_uvs);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_SURFACE_UVS_H_
