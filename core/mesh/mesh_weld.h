// Cleaning an imported triangle soup: merge vertices that coincide (sub-meshes of one body are
// usually exported with duplicated seam vertices) and drop triangles that have no area.
#ifndef DEFORMPLAN_CORE_MESH_MESH_WELD_H_
#define DEFORMPLAN_CORE_MESH_MESH_WELD_H_

#include <string>
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace deformplan {

struct WeldOptions {
  // Vertices closer than this fraction of the bounding-box diagonal are merged.
  double relative_tolerance = 1e-6;

  bool IsValid(std::string* why) const;
};

// What the weld changed; counts refer to the input mesh.
struct WeldReport {
  int num_merged_vertices = 0;           // Input vertices replaced by an earlier coincident one.
  int num_repeated_index_triangles = 0;  // Dropped: two corners are the same welded vertex.
  int num_zero_area_triangles = 0;       // Dropped: distinct corners but (near) collinear.
  int num_unreferenced_vertices = 0;     // Welded vertices no kept triangle uses; removed.
  double absolute_tolerance = 0;         // The merge distance used, meters.

  int num_dropped_triangles() const {
    return num_repeated_index_triangles + num_zero_area_triangles;
  }
};

// Welds `mesh` in place. A vertex merges into the first earlier kept vertex within the
// tolerance (greedy, in input order). A triangle is zero-area when its height over its longest
// side is at most the weld tolerance: flat within the precision the weld assumes.
// Vertices keep their first-seen order; triangles keep their order and winding.
// CHECKs that `options` is valid and every index is in range. With `source_triangles`, it
// receives for each output triangle the index of the input triangle it came from (so
// per-corner data such as UVs can follow the weld).
WeldReport WeldVertices(const WeldOptions& options, SurfaceMesh* mesh,
                        std::vector<int>* source_triangles = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_MESH_WELD_H_
