// The conforming tetrahedralization path: TetGen 1.5 on a closed, manifold,
// non-self-intersecting surface. The tets' boundary is exactly the input surface (plus
// Steiner points on it), so volumes are exact. TetGen is AGPL-3+; this path exists only in
// builds configured with DEFORMPLAN_WITH_TETGEN=ON (check kTetGenAvailable).
#ifndef DEFORMPLAN_CORE_MESH_TETGEN_TETRAHEDRALIZER_H_
#define DEFORMPLAN_CORE_MESH_TETGEN_TETRAHEDRALIZER_H_

#include <string>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

// True when this build links TetGen and TetGenTetrahedralize is defined.
#ifdef DEFORMPLAN_WITH_TETGEN
inline constexpr bool kTetGenAvailable = true;
#else
inline constexpr bool kTetGenAvailable = false;
#endif

struct TetGenOptions {
  // Upper bound on a tet's circumradius / shortest edge (TetGen switch q); 0 turns quality
  // refinement off. TetGen may not terminate below 1.0, hence the lower bound there.
  double max_radius_edge_ratio = 1.414;
  // Upper bound on a tet's volume in m³ (switch a); 0 means unbounded.
  double max_volume = 0.0;

  bool IsValid(std::string* why) const;
};

// Checks that no triangle repeats a corner and, by ComputeMeshTopology's edge counts, that
// every edge has exactly two triangles traversing it in opposite directions (closed,
// edge-manifold, consistently oriented); the error names the fault and its count. Needs no
// TetGen.
Status CheckClosedManifold(const SurfaceMesh& surface);

// Runs TetGen's self-intersection detection (switch d) first and returns an error naming the
// count of intersecting faces instead of calling the mesher, which crashes on such input.
// Then meshes with switches p, q, a; tets are returned positively oriented. Defined only when
// kTetGenAvailable.
StatusOr<TetMesh> TetGenTetrahedralize(const SurfaceMesh& surface, const TetGenOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_TETGEN_TETRAHEDRALIZER_H_
