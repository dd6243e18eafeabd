// Element sizes, shapes and connectivity of a tet mesh: what a user checks after meshing.
#ifndef DEFORMPLAN_CORE_MESH_TET_MESH_STATS_H_
#define DEFORMPLAN_CORE_MESH_TET_MESH_STATS_H_

#include "core/mesh/tet_mesh.h"

namespace deformplan {

struct TetMeshStats {
  double total_volume = 0.0;  // Σ signed volumes, m³.
  double min_volume = 0.0;    // Smallest signed volume; ≤ 0 means inverted or degenerate.
  double max_volume = 0.0;
  // Shape quality 6√2 V / l_rms³ (l_rms the root mean square edge length): 1 for the regular
  // tet, 0 for a flat one, √2 (3/5)^(3/2) ≈ 0.657 for a Freudenthal cube tet.
  double min_quality = 0.0;
  double max_quality = 0.0;
  int num_components = 0;  // Pieces connected through shared triangular faces.
};

// Needs at least one tet.
TetMeshStats ComputeTetMeshStats(const TetMesh& mesh);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_TET_MESH_STATS_H_
