// The precompute pipeline (docs/method.md §1, §6): a user's surface mesh in, a Body out.
//   import → tetrahedralize → FEM → modes → modal derivatives → extended basis → cubature
// Slow (seconds to minutes) and run once per body; the optimizer loads its result.
#ifndef DEFORMPLAN_CORE_BODY_PRECOMPUTE_H_
#define DEFORMPLAN_CORE_BODY_PRECOMPUTE_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/body/body.h"
#include "core/body/body_cubature.h"
#include "core/fem/fem.h"
#include "core/mesh/mesh_import.h"
#include "core/mesh/mesh_topology.h"
#include "core/fem/modal_analysis.h"
#include "core/fem/modal_derivatives.h"
#include "core/base/stage_timer.h"
#include "core/base/status.h"
#include "core/mesh/surface_embedding.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/tet_mesh_stats.h"
#include "core/mesh/tetrahedralize.h"

namespace deformplan {

struct PrecomputeOptions {
  MeshImportOptions import;              // Welding and units (used by PrecomputeFromFile).
  TetrahedralizeOptions tetrahedralize;  // Voxel or TetGen path.
  Material material;                     // E, ν, ρ.
  ModalAnalysisOptions modes;            // r = modes.num_modes non-rigid modes.
  bool modal_derivatives = true;         // false: the extended basis is the r modes alone.
  ExtendedBasisOptions extended_basis;   // Derivative columns kept (used if modal_derivatives).
  bool cubature = true;                  // false: no cubature sets are trained or stored.
  BodyCubatureOptions cubature_training;
  // The memory the precompute may use, bytes; ≤ 0: the machine's physical memory. Checked on
  // EstimatePrecomputeBytes once the tet mesh is known, before FEM and modes.
  double max_memory_bytes = 0;

  // False, naming the sub-struct, field and value in *why.
  bool IsValid(std::string* why) const;
};

// A lower bound on the precompute's peak memory for a tet mesh of `num_vertices` (N = 3V dofs):
// the shift-invert eigensolver's 2r + 1 Lanczos vectors, the r modes, the extended basis of
// r + d columns and the d derivative right-hand sides (d = min(max_derivatives, r(r+1)/2)),
// each N doubles, plus K, M and the factor of K at ~100 stored entries per row of 12 bytes.
double EstimatePrecomputeBytes(int num_vertices, const PrecomputeOptions& options);

// What each stage produced, for the tool's summary and JSON (core/body/body_summary.h).
struct PrecomputeReport {
  std::string source;    // Mesh path, or "" for PrecomputeFromSurface.
  MeshTopology surface;  // Of the imported surface, meters.
  TetMethod tet_method = TetMethod::kVoxel;
  VoxelTetrahedralizerReport voxel;  // Filled by the voxel path only.
  SurfaceEmbeddingReport embedding;
  TetMeshStats tet_stats;
  int num_vertices = 0;            // V of the tet mesh.
  int num_tets = 0;                // E.
  double volume_m3 = 0.0;          // Σ element volumes.
  double mass_kg = 0.0;            // Σ lumped masses = density × volume.
  Eigen::VectorXd frequencies_hz;  // r, ascending, rigid modes excluded.
  int num_rigid_modes = 0;         // Zero-energy modes found (6 for one free body).
  int extended_basis_columns = 0;  // m (r when modal derivatives are off).
  std::vector<CubatureSetReport> cubature;
  // In stage order: "import" (PrecomputeFromFile only), "tetrahedralize", "fem", "modes",
  // "modal_derivatives" and "extended_basis" (if enabled), "cubature" (if enabled).
  std::vector<StageTiming> timings;
};

// Runs every stage on the file at `path`. Errors name the stage and, for the import, start
// with `path`. `report` (may be null) is filled as far as the pipeline got. Stage progress goes
// to LOG(INFO).
StatusOr<Body> PrecomputeFromFile(const std::string& path, const PrecomputeOptions& options,
                                  PrecomputeReport* report);

// The same from an already imported surface in meters (options.import is not used).
StatusOr<Body> PrecomputeFromSurface(const SurfaceMesh& surface, const PrecomputeOptions& options,
                                     PrecomputeReport* report);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BODY_PRECOMPUTE_H_
