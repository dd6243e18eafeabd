// A precomputed body: everything the optimizer needs from the (slow) precompute stage.
#ifndef DEFORMPLAN_CORE_BODY_BODY_H_
#define DEFORMPLAN_CORE_BODY_BODY_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/fem/fem.h"
#include "core/mesh/tet_mesh.h"

namespace deformplan {

// A trained cubature set: Σ_all g_k ≈ Σ_{k ∈ indices} weights_k g_k.
struct StoredCubature {
  std::string name;           // What the set approximates, e.g. "kinetic".
  Eigen::VectorXi indices;    // Selected items (elements, vertices or patches).
  Eigen::VectorXd weights;    // Non-negative weight per selected item.
  double fraction = 0;        // |indices| / number of candidate items.
  double heldout_error = 0;   // Relative force error on held-out poses.
};

struct Body {
  std::string source_mesh;                    // Path of the user's mesh, for provenance.
  // FileChecksum of that mesh file, so that a scene can tell its own body from another mesh's;
  // 0 for a body made from a surface in memory (PrecomputeFromSurface).
  uint64_t source_mesh_checksum = 0;
  TetMesh mesh;                               // The simulation mesh.
  std::optional<SurfaceEmbedding> embedding;  // The render surface bound to `mesh`, if any.
  Material material;
  Eigen::VectorXd eigenvalues;                // r generalized eigenvalues λ of K φ = λ M φ, ascending.
  Eigen::MatrixXd modes;                      // 3V × r mass-orthonormal non-rigid modes.
  Eigen::MatrixXd extended_basis;             // 3V × m linear modes plus modal derivatives (may be empty).
  std::vector<StoredCubature> cubature;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BODY_BODY_H_
