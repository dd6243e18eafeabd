#include "core/fem/modal_derivatives.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <utility>
#include <vector>

#include <Eigen/QR>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_for.h>

#include "core/fem/mass_orthogonal_basis.h"
#include "core/math/sparse_spd_solver.h"
#include "core/fem/stvk.h"

namespace deformplan {
namespace {

constexpr int kNumRigidModes = 6;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// 9r × E: rows 9i..9i+8 of column t are vec(G_t φ_i), the displacement gradient of mode i.
Eigen::MatrixXd ModeGradients(const FemModel& model, const Eigen::MatrixXd& modes) {
  const int r = static_cast<int>(modes.cols());
  Eigen::MatrixXd gradients(9 * r, model.num_tets());
  tbb::parallel_for(0, model.num_tets(), [&](int t) {
    Eigen::Matrix<double, 12, Eigen::Dynamic> corners(12, r);
    for (int c = 0; c < 4; ++c) corners.middleRows<3>(3 * c) = modes.middleRows<3>(3 * model.mesh.tets(c, t));
    const Eigen::Matrix<double, 9, Eigen::Dynamic> element = model.gradient_operators[t] * corners;
    gradients.col(t) = Eigen::Map<const Eigen::VectorXd>(element.data(), 9 * r);
  });
  return gradients;
}

// 3V × r(r+1)/2: column PairColumn(i, j) is −(H : φ_i) φ_j. This is the batch of
// StvkRestHessianContraction over all pairs: elements outer (each element's mode gradients
// are read once), pairs inner, accumulated as P × 3V so that one DOF's pair values are
// contiguous. The elements are split into at most kSumBlocks fixed blocks whose partial sums
// are added in a fixed tree (parallel_deterministic_reduce), so the result is bit-identical
// run to run and for any thread count; per-thread sums summed in a scheduling-dependent order
// made the precompute, and every plan on its body, differ in the fifth digit between runs.
Eigen::MatrixXd NegativeHessianContractions(const FemModel& model, const Eigen::MatrixXd& modes,
                                            const ModalDerivatives& layout) {
  const int r = layout.num_modes;
  const int num_pairs = r * (r + 1) / 2;
  const Eigen::MatrixXd gradients = ModeGradients(model, modes);
  constexpr int kSumBlocks = 16;
  const int grain = std::max(1, (model.num_tets() + kSumBlocks - 1) / kSumBlocks);
  const auto add_block = [&](const tbb::blocked_range<int>& range, Eigen::MatrixXd sum) {
    if (sum.size() == 0) sum = Eigen::MatrixXd::Zero(num_pairs, modes.rows());
    Eigen::Matrix<double, 9, Eigen::Dynamic> stress(9, num_pairs);
    Eigen::Matrix<double, 12, Eigen::Dynamic> force(12, num_pairs);
    for (int t = range.begin(); t < range.end(); ++t) {
      const double* gradient = gradients.col(t).data();
      for (int i = 0; i < r; ++i)
        for (int j = i; j < r; ++j) {
          const Eigen::Matrix3d dp = StvkRestStressSecondDifferential(
              model.material, Eigen::Map<const Eigen::Matrix3d>(gradient + 9 * i),
              Eigen::Map<const Eigen::Matrix3d>(gradient + 9 * j));
          stress.col(layout.PairColumn(i, j)) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(dp.data());
        }
      force.noalias() = model.gradient_operators[t].transpose() * stress;
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k)
          sum.col(3 * model.mesh.tets(c, t) + k) -= model.element_volumes(t) * force.row(3 * c + k).transpose();
    }
    return sum;
  };
  // The identity is empty (no allocation per block until it is used).
  const auto join = [](Eigen::MatrixXd a, const Eigen::MatrixXd& b) -> Eigen::MatrixXd {
    if (a.size() == 0) return b;
    if (b.size() > 0) a += b;
    return a;
  };
  Eigen::MatrixXd total = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<int>(0, model.num_tets(), grain), Eigen::MatrixXd(), add_block, join);
  if (total.size() == 0) total = Eigen::MatrixXd::Zero(num_pairs, modes.rows());
  return total.transpose();
}

// Six DOFs on which the rigid modes are best conditioned (pivoted QR of Rᵀ): fixing them to
// zero removes K's null space without constraining deformation.
std::vector<int> RigidFixingDofs(const Eigen::MatrixXd& rigid) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(rigid.transpose());
  std::vector<int> dofs(qr.colsPermutation().indices().data(),
                        qr.colsPermutation().indices().data() + kNumRigidModes);
  std::sort(dofs.begin(), dofs.end());
  return dofs;
}

// K with the rows and columns of `fixed` removed; free_index maps full → reduced (−1 if fixed).
Eigen::SparseMatrix<double> RemoveDofs(const Eigen::SparseMatrix<double>& k, const std::vector<int>& fixed,
                                       std::vector<int>* free_index) {
  free_index->assign(k.rows(), 0);
  for (int dof : fixed) (*free_index)[dof] = -1;
  int next = 0;
  for (int& index : *free_index) index = index < 0 ? -1 : next++;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(k.nonZeros());
  for (int col = 0; col < k.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(k, col); it; ++it) {
      const int row = (*free_index)[it.row()], column = (*free_index)[it.col()];
      if (row >= 0 && column >= 0) triplets.emplace_back(row, column, it.value());
    }
  Eigen::SparseMatrix<double> reduced(next, next);
  reduced.setFromTriplets(triplets.begin(), triplets.end());
  return reduced;
}

}  // namespace

int ModalDerivatives::PairColumn(int i, int j) const {
  if (i > j) std::swap(i, j);
  CHECK(0 <= i && j < num_modes) << "mode pair (" << i << ", " << j << ") outside [0, " << num_modes << ")";
  return i * num_modes - i * (i - 1) / 2 + (j - i);
}

StatusOr<ModalDerivatives> ComputeModalDerivatives(const FemModel& model, const Eigen::MatrixXd& modes) {
  const int num_dofs = 3 * model.num_vertices();
  if (modes.rows() != num_dofs || modes.cols() == 0) {
    std::ostringstream message;
    message << "modal derivatives: modes are " << modes.rows() << " × " << modes.cols() << ", need "
            << num_dofs << " × r with r ≥ 1";
    return Status::Error(message.str());
  }
  ModalDerivatives result;
  result.num_modes = static_cast<int>(modes.cols());
  const Eigen::MatrixXd rigid = RigidModes(model);

  auto start = std::chrono::steady_clock::now();
  Eigen::MatrixXd rhs = NegativeHessianContractions(model, modes, result);
  // Π: the rigid part of the force would accelerate the free body rather than deform it.
  rhs -= model.mass * (rigid * (rigid.transpose() * rhs));
  result.rhs_seconds = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  const std::vector<int> fixed = RigidFixingDofs(rigid);
  std::vector<int> free_index;
  SparseSpdSolver solver;
  if (Status status = solver.Factor(RemoveDofs(model.stiffness, fixed, &free_index)); !status.ok())
    return Status::Error("modal derivatives: stiffness with rigid DOFs fixed: " + status.message());
  result.factor_seconds = SecondsSince(start);

  // Π b lies in the range of K, so the solution with the six DOFs at zero solves the full
  // system; the M-projection then picks the representative with RᵀMΨ = 0.
  start = std::chrono::steady_clock::now();
  Eigen::MatrixXd free_rhs(solver.rows(), rhs.cols());
  for (int dof = 0; dof < num_dofs; ++dof)
    if (free_index[dof] >= 0) free_rhs.row(free_index[dof]) = rhs.row(dof);
  const Eigen::MatrixXd free_solution = solver.Solve(free_rhs);
  result.derivatives = Eigen::MatrixXd::Zero(num_dofs, rhs.cols());
  for (int dof = 0; dof < num_dofs; ++dof)
    if (free_index[dof] >= 0) result.derivatives.row(dof) = free_solution.row(free_index[dof]);
  ProjectOutRigidModes(model.mass, rigid, &result.derivatives);
  result.solve_seconds = SecondsSince(start);
  return result;
}

bool ExtendedBasisOptions::IsValid(std::string* why) const {
  std::ostringstream message;
  if (max_derivatives < 0) {
    message << "ExtendedBasisOptions.max_derivatives = " << max_derivatives << " must be ≥ 0";
  } else if (!(relative_drop_tolerance > 0 && relative_drop_tolerance < 1)) {
    message << "ExtendedBasisOptions.relative_drop_tolerance = " << relative_drop_tolerance
            << " must lie in (0, 1)";
  } else {
    return true;
  }
  if (why != nullptr) *why = message.str();
  return false;
}

StatusOr<Eigen::MatrixXd> BuildExtendedBasis(const FemModel& model, const LinearModes& linear_modes,
                                             const ModalDerivatives& derivatives,
                                             const ExtendedBasisOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("extended basis: " + why);
  const int r = static_cast<int>(linear_modes.modes.cols());
  if (derivatives.num_modes != r || linear_modes.eigenvalues.size() != r ||
      derivatives.derivatives.rows() != linear_modes.modes.rows()) {
    std::ostringstream message;
    message << "extended basis: " << r << " linear modes but derivatives of " << derivatives.num_modes;
    return Status::Error(message.str());
  }
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < r; ++i)
    for (int j = i; j < r; ++j) pairs.emplace_back(i, j);
  const Eigen::VectorXd& lambda = linear_modes.eigenvalues;
  std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
    return lambda(a.first) * lambda(a.second) < lambda(b.first) * lambda(b.second);
  });
  const int num_derivatives = std::min<int>(options.max_derivatives, static_cast<int>(pairs.size()));

  Eigen::MatrixXd candidates(linear_modes.modes.rows(), r + num_derivatives);
  candidates.leftCols(r) = linear_modes.modes;
  for (int d = 0; d < num_derivatives; ++d)
    candidates.col(r + d) = derivatives.derivatives.col(derivatives.PairColumn(pairs[d].first, pairs[d].second));
  // The rigid modes go first so every kept vector is M-orthogonal to them, then are removed.
  Eigen::MatrixXd with_rigid(candidates.rows(), kNumRigidModes + candidates.cols());
  with_rigid << RigidModes(model), candidates;
  const Eigen::MatrixXd orthonormal = MassGramSchmidt(model.mass, with_rigid, options.relative_drop_tolerance);
  return Eigen::MatrixXd(orthonormal.rightCols(orthonormal.cols() - kNumRigidModes));
}

}  // namespace deformplan
