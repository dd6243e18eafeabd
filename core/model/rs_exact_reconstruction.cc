#include "core/model/rs_exact_reconstruction.h"

#include <sstream>

#include <glog/logging.h>

#include "core/math/centre_of_mass.h"

namespace deformplan {
namespace {

// Relative size of the smallest LDLᵀ pivot below which the pinned system counts as singular.
constexpr double kSingularPivot = 1e-12;

}  // namespace

StatusOr<std::unique_ptr<RsExactReconstruction>> RsExactReconstruction::Create(
    const FemModel& fem, const Eigen::MatrixXd& basis) {
  const int v = fem.num_vertices();
  if (basis.rows() != 3 * v || !basis.allFinite()) {
    std::ostringstream s;
    s << "RsExactReconstruction: basis is " << basis.rows() << " × " << basis.cols()
      << ", expected 3V = " << 3 * v << " finite rows";
    return Status::Error(s.str());
  }
  std::unique_ptr<RsExactReconstruction> out(new RsExactReconstruction());
  out->num_modes_ = static_cast<int>(basis.cols());
  out->masses_ = fem.vertex_masses;
  out->tets_ = fem.mesh.tets;
  out->maps_.reserve(fem.num_tets());
  out->weighted_gradient_transposes_.reserve(fem.num_tets());
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(fem.num_tets()) * 144);
  for (int e = 0; e < fem.num_tets(); ++e) {
    const ElementGradientOperator& g = fem.gradient_operators[e];
    out->maps_.push_back(MakeRsElementMap(g, ElementBasis(fem.mesh, e, basis)));
    out->weighted_gradient_transposes_.push_back(fem.element_volumes[e] * g.transpose());
    const Eigen::Matrix<double, 12, 12> block = out->weighted_gradient_transposes_.back() * g;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            const int row = 3 * fem.mesh.tets(a, e) + i - 3, col = 3 * fem.mesh.tets(b, e) + j - 3;
            if (row >= 0 && col >= 0) triplets.emplace_back(row, col, block(3 * a + i, 3 * b + j));
          }
  }
  Eigen::SparseMatrix<double> pinned(3 * v - 3, 3 * v - 3);
  pinned.setFromTriplets(triplets.begin(), triplets.end());
  out->pinned_laplacian_.compute(pinned);
  const Eigen::VectorXd pivots = out->pinned_laplacian_.vectorD();
  if (out->pinned_laplacian_.info() != Eigen::Success ||
      pivots.minCoeff() <= kSingularPivot * pivots.cwiseAbs().maxCoeff()) {
    return Status::Error(
        "RsExactReconstruction: the mesh's gradient Laplacian is singular with one vertex "
        "pinned; the tet mesh is probably not connected");
  }
  return out;
}

void RsExactReconstruction::EvaluateShape(const Eigen::VectorXd& u,
                                          const std::vector<int>& vertices,
                                          Derivatives derivatives, BodyShape* shape) const {
  const int r = num_modes_;
  const int v = num_vertices();
  CHECK_EQ(u.size(), r);
  // Right-hand sides b = Σ_e V_e G_eᵀ vec F̃_e and its derivatives, side by side:
  // column 0 the value, then r first derivatives, then r(r+1)/2 packed second derivatives.
  const bool first = derivatives != Derivatives::kNone;
  const bool second = derivatives == Derivatives::kFirstAndSecond;
  const int first_col = 1, second_col = 1 + (first ? r : 0);
  const int packed = PackedSymmetricSize(r);
  const int cols = second_col + (second ? packed : 0);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3 * v, cols);
  Eigen::Matrix<double, 12, Eigen::Dynamic> local(12, cols);
  RsElementJet jet;
  for (int e = 0; e < static_cast<int>(maps_.size()); ++e) {
    EvaluateRsElement(maps_[e], u, derivatives, &jet);
    const Eigen::Matrix<double, 12, 9>& gtv = weighted_gradient_transposes_[e];
    local.col(0) = gtv * jet.deformation;
    if (first) local.middleCols(first_col, r).noalias() = gtv * jet.first;
    if (second) local.middleCols(second_col, packed).noalias() = gtv * jet.second;
    for (int a = 0; a < 4; ++a) rhs.middleRows<3>(3 * tets_(a, e)) += local.middleRows<3>(3 * a);
  }
  // G_e annihilates translations, so b ⟂ translations and the pinned solution satisfies the
  // full normal equations; the centre-of-mass shift then selects the constrained minimizer.
  Eigen::MatrixXd solution(3 * v, cols);
  solution.topRows<3>().setZero();
  solution.bottomRows(3 * v - 3) = pinned_laplacian_.solve(rhs.bottomRows(3 * v - 3));
  RemoveMassWeightedMean(masses_, &solution);

  const int k = static_cast<int>(vertices.size());
  shape->positions.resize(3, k);
  shape->jacobians.assign(first ? k : 0, Eigen::Matrix3Xd());
  shape->hessians.assign(second ? k : 0, Eigen::MatrixXd());
  for (int a = 0; a < k; ++a) {
    const int j = vertices[a];
    CHECK(j >= 0 && j < v) << "vertex " << j;
    const auto rows = solution.middleRows<3>(3 * j);
    shape->positions.col(a) = rows.col(0);
    if (first) shape->jacobians[a] = rows.middleCols(first_col, r);
    if (second) UnpackVertexHessian(rows.middleCols(second_col, packed), r, &shape->hessians[a]);
  }
}

}  // namespace deformplan
