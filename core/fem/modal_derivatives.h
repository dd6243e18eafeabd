// Modal derivatives (Barbič & James 2005) of a free St. Venant–Kirchhoff body, and the extended
// basis of linear modes plus derivatives that the reduced model's Euclidean basis is built on.
//
// For linear modes φ_i, φ_j the derivative Ψ_ij solves
//   K Ψ_ij = −Π (H : φ_i) φ_j,   RᵀM Ψ_ij = 0,
// with H the third derivative of the StVK energy at rest (core/fem/stvk.h), R the M-orthonormal
// rigid modes and Π = I − M R Rᵀ the projection that removes the force's rigid part (the same
// system with Lagrange multipliers for the constraint). Ψ_ii is the second-order term of the
// nonlinear static response to the load α K φ_i, with the load's rigid part balanced by a
// rigid body force M R μ and RᵀM u = 0: u(α) = α φ_i + ½ α² Ψ_ii + O(α³) (tested so).
#ifndef DEFORMPLAN_CORE_FEM_MODAL_DERIVATIVES_H_
#define DEFORMPLAN_CORE_FEM_MODAL_DERIVATIVES_H_

#include <limits>
#include <string>

#include <Eigen/Core>

#include "core/fem/fem.h"
#include "core/fem/modal_analysis.h"
#include "core/base/status.h"

namespace deformplan {

struct ModalDerivatives {
  int num_modes = 0;            // r.
  Eigen::MatrixXd derivatives;  // 3V × r(r+1)/2, column PairColumn(i, j) = Ψ_ij; RᵀMΨ = 0.
  // Stage wall times, seconds.
  double rhs_seconds = 0;     // −Π (H : φ_i) φ_j for all pairs.
  double factor_seconds = 0;  // Cholesky of K with six rigid-fixing DOFs removed.
  double solve_seconds = 0;   // all r(r+1)/2 solves and the rigid projection.

  // Column of Ψ_ij = Ψ_ji in `derivatives`; pairs (0,0), (0,1), …, (0,r−1), (1,1), ….
  int PairColumn(int i, int j) const;
};

// Ψ_ij for all i ≤ j of the 3V × r `modes` (typically LinearModes::modes). K is factored once;
// fails if that factorization fails.
StatusOr<ModalDerivatives> ComputeModalDerivatives(const FemModel& model, const Eigen::MatrixXd& modes);

struct ExtendedBasisOptions {
  // Derivatives appended, taken in ascending λ_i λ_j (the pairs that matter most at low energy,
  // the weighting of Barbič & James 2005); ≥ 0, all by default.
  int max_derivatives = std::numeric_limits<int>::max();
  // A vector is dropped when less than this fraction of its M-norm is independent of the
  // vectors before it; in (0, 1).
  double relative_drop_tolerance = 1e-6;
  bool IsValid(std::string* why) const;
};

// [Φ, Ψ…] mass-Gram–Schmidt orthonormalized (linear modes first, unchanged up to round-off),
// 3V × (r + kept derivatives), M-orthonormal and M-orthogonal to the rigid modes.
StatusOr<Eigen::MatrixXd> BuildExtendedBasis(const FemModel& model, const LinearModes& linear_modes,
                                             const ModalDerivatives& derivatives,
                                             const ExtendedBasisOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_FEM_MODAL_DERIVATIVES_H_
