#include "core/mass_orthogonal_basis.h"

#include <cmath>

#include <Eigen/Geometry>

namespace deformplan {

Eigen::MatrixXd RigidModes(const FemModel& model) {
  const int num_vertices = model.num_vertices();
  const Eigen::Vector3d centre =
      model.mesh.rest * model.vertex_masses / model.total_mass();
  Eigen::MatrixXd rigid = Eigen::MatrixXd::Zero(3 * num_vertices, 6);
  for (int v = 0; v < num_vertices; ++v) {
    const Eigen::Vector3d r = model.mesh.rest.col(v) - centre;
    for (int axis = 0; axis < 3; ++axis) {
      rigid(3 * v + axis, axis) = 1.0;
      // Column 3 + axis: e_axis × r.
      rigid.block<3, 1>(3 * v, 3 + axis) = Eigen::Vector3d::Unit(axis).cross(r);
    }
  }
  Eigen::MatrixXd orthonormal = MassGramSchmidt(model.mass, rigid, 1e-10);
  CHECK_EQ(orthonormal.cols(), 6) << "rigid modes are dependent: the mesh is degenerate (collinear)";
  return orthonormal;
}

void ProjectOutRigidModes(const Eigen::SparseMatrix<double>& mass, const Eigen::MatrixXd& rigid,
                          Eigen::MatrixXd* vectors) {
  CHECK_EQ(rigid.rows(), vectors->rows());
  const Eigen::MatrixXd coefficients = rigid.transpose() * (mass * *vectors);
  vectors->noalias() -= rigid * coefficients;
}

Eigen::MatrixXd MassGramSchmidt(const Eigen::SparseMatrix<double>& mass, const Eigen::MatrixXd& vectors,
                                double relative_drop_tolerance) {
  CHECK_EQ(mass.rows(), vectors.rows());
  Eigen::MatrixXd basis(vectors.rows(), vectors.cols());
  Eigen::MatrixXd mass_basis(vectors.rows(), vectors.cols());  // M times each kept column.
  int kept = 0;
  for (int c = 0; c < vectors.cols(); ++c) {
    Eigen::VectorXd v = vectors.col(c);
    const double initial_norm = std::sqrt(v.dot(mass * v));
    if (!(initial_norm > 0)) continue;
    // Classical Gram–Schmidt applied twice ("twice is enough"): as stable as the modified
    // variant, but as matrix–vector products.
    for (int pass = 0; pass < 2; ++pass)
      v.noalias() -= basis.leftCols(kept) * (mass_basis.leftCols(kept).transpose() * v);
    const Eigen::VectorXd mass_v = mass * v;
    const double norm = std::sqrt(v.dot(mass_v));
    if (norm <= relative_drop_tolerance * initial_norm) continue;
    basis.col(kept) = v / norm;
    mass_basis.col(kept) = mass_v / norm;
    ++kept;
  }
  return basis.leftCols(kept);
}

}  // namespace deformplan
