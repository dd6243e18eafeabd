// Bases orthonormal in the mass inner product <a, b>_M = aᵀ M b: the rigid-body modes of a
// free body and mass Gram–Schmidt, used by the modal analysis and the modal derivatives.
#ifndef DEFORMPLAN_CORE_FEM_MASS_ORTHOGONAL_BASIS_H_
#define DEFORMPLAN_CORE_FEM_MASS_ORTHOGONAL_BASIS_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/fem/fem.h"

namespace deformplan {

// The six rigid-body modes of the free body, 3V × 6 with RᵀMR = I: translations along x, y, z
// and infinitesimal rotations about the centre of mass, in that order before orthonormalization.
Eigen::MatrixXd RigidModes(const FemModel& model);

// vectors ← vectors − R (RᵀM vectors): removes the rigid component in the mass inner product
// (R must be M-orthonormal, 3V × 6; vectors 3V × k).
void ProjectOutRigidModes(const Eigen::SparseMatrix<double>& mass, const Eigen::MatrixXd& rigid,
                          Eigen::MatrixXd* vectors);

// Gram–Schmidt in the mass inner product, column by column in order (two orthogonalization
// passes per column, for stability). A column whose M-norm after orthogonalization falls below
// relative_drop_tolerance × its M-norm before is dropped as dependent. Returns the kept,
// M-orthonormal columns (3V × k', k' ≤ k); leading columns that are already M-orthonormal are
// returned unchanged up to round-off.
Eigen::MatrixXd MassGramSchmidt(const Eigen::SparseMatrix<double>& mass, const Eigen::MatrixXd& vectors,
                                double relative_drop_tolerance);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_FEM_MASS_ORTHOGONAL_BASIS_H_
