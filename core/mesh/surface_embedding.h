// Binds a render surface to a tet mesh: each surface vertex gets the tet holding it and
// barycentric weights, so it follows the deforming body.
#ifndef DEFORMPLAN_CORE_MESH_SURFACE_EMBEDDING_H_
#define DEFORMPLAN_CORE_MESH_SURFACE_EMBEDDING_H_

#include <string>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

struct SurfaceEmbeddingOptions {
  // A vertex is inside a tet when all four weights are ≥ −tolerance (dimensionless).
  double tolerance = 1e-9;

  bool IsValid(std::string* why) const;
};

struct SurfaceEmbeddingReport {
  int num_outside = 0;        // Vertices inside no tet, bound to the nearest one instead.
  double max_distance = 0.0;  // Largest distance from such a vertex to the mesh, meters.
};

// For every vertex of `surface`, finds a tet whose weights are all ≥ −tolerance (the one with
// the largest smallest weight among candidates). A vertex outside every tet is bound to the
// closest point of the mesh, with that point's weights in its tet (all ≥ 0), and the
// distance is reported. Weights always sum to 1 and are ≥ −tolerance. Candidate tets
// come from a uniform grid of tet bounding boxes searched in growing rings, so the cost is
// about O(V_s + E). Errors for an invalid surface, an empty tet mesh or degenerate tets.
StatusOr<SurfaceEmbedding> EmbedSurface(const TetMesh& mesh, const SurfaceMesh& surface,
                                        const SurfaceEmbeddingOptions& options = {},
                                        SurfaceEmbeddingReport* report = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_SURFACE_EMBEDDING_H_
