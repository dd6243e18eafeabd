// One entry point from a render surface to a tet mesh with the surface embedded in it.
#ifndef DEFORMPLAN_CORE_MESH_TETRAHEDRALIZE_H_
#define DEFORMPLAN_CORE_MESH_TETRAHEDRALIZE_H_

#include <string>

#include "core/base/status.h"
#include "core/mesh/surface_embedding.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/tet_mesh.h"
#include "core/mesh/tetgen_tetrahedralizer.h"
#include "core/mesh/voxel_tetrahedralizer.h"

namespace deformplan {

enum class TetMethod {
  kVoxel,   // Robust: any surface (open, multi-part, self-intersecting); boundary is voxelized.
  kTetGen,  // Conforming: closed manifold surfaces without self-intersections; needs TetGen.
};

// "voxel" or "tetgen".
const char* TetMethodName(TetMethod method);
// Inverse of TetMethodName; an error naming `name` otherwise.
StatusOr<TetMethod> ParseTetMethod(const std::string& name);

struct TetrahedralizeOptions {
  TetMethod method = TetMethod::kVoxel;
  VoxelTetrahedralizerOptions voxel;  // Used by kVoxel.
  TetGenOptions tetgen;               // Used by kTetGen.
  SurfaceEmbeddingOptions embedding;  // Used by both.

  // Also false for kTetGen in a build without TetGen.
  bool IsValid(std::string* why) const;
};

struct TetrahedralizeResult {
  TetMesh mesh;
  SurfaceEmbedding embedding;        // The input surface bound to `mesh`.
  VoxelTetrahedralizerReport voxel;  // Filled by kVoxel only.
  SurfaceEmbeddingReport embedding_report;
};

// Meshes `surface` with options.method and embeds the surface's vertices in the result.
StatusOr<TetrahedralizeResult> Tetrahedralize(const SurfaceMesh& surface,
                                              const TetrahedralizeOptions& options = {});

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_TETRAHEDRALIZE_H_
