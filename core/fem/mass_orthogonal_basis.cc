#include "core/fem/mass_orthogonal_basis.h"

#include <algorithm>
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
  // Columns are taken in blocks: the projection against all earlier blocks is a matrix–matrix
  // product, only the projection within a block goes column by column. Classical Gram–Schmidt
  // applied twice ("twice is enough") is as stable as the modified variant.
  constexpr int kBlock = 32;
  Eigen::MatrixXd basis(vectors.rows(), vectors.cols());
  Eigen::MatrixXd mass_basis(vectors.rows(), vectors.cols());  // M times each kept column.
  int kept = 0;
  for (int start = 0; start < vectors.cols(); start += kBlock) {
    const int width = std::min<int>(kBlock, static_cast<int>(vectors.cols()) - start);
    Eigen::MatrixXd block = vectors.middleCols(start, width);
    const Eigen::VectorXd initial_norms = (block.transpose() * (mass * block)).diagonal().cwiseSqrt();
    for (int pass = 0; pass < 2; ++pass)
      block.noalias() -= basis.leftCols(kept) * (mass_basis.leftCols(kept).transpose() * block);
    const int block_begin = kept;
    for (int c = 0; c < width; ++c) {
      if (!(initial_norms(c) > 0)) continue;
      Eigen::VectorXd v = block.col(c);
      for (int pass = 0; pass < 2; ++pass)
        v.noalias() -= basis.middleCols(block_begin, kept - block_begin) *
                       (mass_basis.middleCols(block_begin, kept - block_begin).transpose() * v);
      const Eigen::VectorXd mass_v = mass * v;
      const double norm = std::sqrt(v.dot(mass_v));
      if (norm <= relative_drop_tolerance * initial_norms(c)) continue;
      basis.col(kept) = v / norm;
      mass_basis.col(kept) = mass_v / norm;
      ++kept;
    }
  }
  return basis.leftCols(kept);
}

}  // namespace deformplan
