// Linear vibration modes of a free body: the lowest non-rigid solutions of K φ = λ M φ.
#ifndef DEFORMPLAN_CORE_FEM_MODAL_ANALYSIS_H_
#define DEFORMPLAN_CORE_FEM_MODAL_ANALYSIS_H_

#include <string>

#include <Eigen/Core>

#include "core/fem/fem.h"
#include "core/base/status.h"

namespace deformplan {

struct ModalAnalysisOptions {
  int num_modes = 20;             // r, non-rigid modes returned; ≥ 1 and r + 6 < 3V.
  double tolerance = 1e-10;       // Spectra's relative tolerance on the Ritz values; in (0, 1e-3].
  int max_iterations = 1000;      // Spectra's restart limit; ≥ 1.
  // Shift σ = −relative_shift · max_i K_ii / M_ii: below 0, so K − σM is SPD despite the rigid
  // modes, and near the bottom of the spectrum (max K_ii/M_ii ~ λ_max), where shift-invert
  // converges fastest.
  double relative_shift = 1e-6;   // in (0, 1).
  // An elastic eigenvalue counts as an extra zero-energy mode (a disconnected part or a
  // mechanism) if |λ| ≤ rigid_threshold · E / (ρ D²), D the bounding-box diagonal.
  double rigid_threshold = 1e-6;  // in (0, 1).
  bool IsValid(std::string* why) const;
};

struct LinearModes {
  Eigen::MatrixXd modes;           // 3V × r, ΦᵀMΦ = I and RᵀMΦ = 0 for the rigid modes R.
  Eigen::VectorXd eigenvalues;     // r, λ ascending, 1/s².
  Eigen::VectorXd frequencies_hz;  // r, √λ / 2π.
  int num_rigid_modes = 0;         // zero-energy modes: 6 rigid + extra ones found (6: free body).
  double shift = 0;                // σ used.
  int iterations = 0;              // Spectra restarts.
  int num_operations = 0;          // shift-inverted solves.
};

// The lowest options.num_modes non-rigid modes by shift-invert Lanczos (Spectra) with the six
// exact rigid modes deflated. Fails on invalid options, a failed factorization,
// non-convergence, or if further near-zero eigenvalues show the mesh is not one free body
// (e.g. several disconnected parts).
StatusOr<LinearModes> ComputeLinearModes(const FemModel& model, const ModalAnalysisOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_FEM_MODAL_ANALYSIS_H_
