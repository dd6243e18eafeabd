// The body's boundary triangles ("surface patches" abc, docs/method.md §2 drag): the faces of
// a tet mesh that belong to exactly one tetrahedron, oriented outward. Fluid drag acts on them.
#ifndef DEFORMPLAN_CORE_MESH_SURFACE_PATCHES_H_
#define DEFORMPLAN_CORE_MESH_SURFACE_PATCHES_H_

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

struct SurfacePatches {
  // 3 × F corner indices (a, b, c) into the tet mesh's vertices, counter-clockwise seen from
  // outside: (x_b − x_a) × (x_c − x_a) points out of the body.
  Eigen::Matrix3Xi triangles;
  Eigen::VectorXd rest_areas;  // F rest areas, m².

  int num_patches() const { return static_cast<int>(triangles.cols()); }
};

// The boundary faces of `mesh` (positively oriented tets, see TetMesh), in a deterministic
// order (by the tet that owns them, then by the opposite corner). Fails, naming the face's
// corners, if a face is shared by more than two tets (not a manifold volume mesh), and on a
// mesh without tetrahedra.
StatusOr<SurfacePatches> ExtractSurfacePatches(const TetMesh& mesh);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_SURFACE_PATCHES_H_
