// The only TU that instantiates Spectra (11–16 s to compile): keep it that way.
#include "core/fem/modal_analysis.h"

#include <algorithm>
#include <sstream>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include "core/fem/mass_orthogonal_basis.h"
#include "core/math/sparse_spd_solver.h"

namespace deformplan {
namespace {

constexpr int kNumRigidModes = 6;
constexpr double kPi = 3.14159265358979323846;

// Spectra's shift-invert operation y = Π (K − σM)⁻¹ x with Π = I − R RᵀM, R the exact rigid
// modes. Π deflates the six-fold rigid eigenvalue: a single-vector Lanczos finds a multiple
// eigenvalue's copies only through round-off and was seen to miss one of the six (a 120×6×6
// beam). The M-orthogonal complement of R is invariant under (K − σM)⁻¹M, so Π commutes with
// it and the deflated operator stays M-symmetric. Spectra's set_shift cannot fail, so a failed
// factorization is remembered and reported after the solve.
class DeflatedShiftInvertOp {
 public:
  using Scalar = double;
  DeflatedShiftInvertOp(const Eigen::SparseMatrix<double>& k, const Eigen::SparseMatrix<double>& m,
                        const Eigen::MatrixXd& rigid)
      : k_(k), m_(m), rigid_(rigid), mass_rigid_(m * rigid) {}
  Eigen::Index rows() const { return k_.rows(); }
  Eigen::Index cols() const { return k_.cols(); }
  void set_shift(const double& sigma) { status_ = solver_.Factor(k_ - sigma * m_); }
  void perform_op(const double* x, double* y) const {
    if (!status_.ok()) {  // Spectra has no error path; keep the iteration finite.
      Eigen::Map<Eigen::VectorXd>(y, rows()).setZero();
      return;
    }
    Eigen::Map<Eigen::VectorXd> out(y, rows());
    out = solver_.Solve(Eigen::Map<const Eigen::VectorXd>(x, rows()));
    out -= rigid_ * (mass_rigid_.transpose() * out);
  }
  const Status& status() const { return status_; }

 private:
  const Eigen::SparseMatrix<double>& k_;
  const Eigen::SparseMatrix<double>& m_;
  const Eigen::MatrixXd& rigid_;
  const Eigen::MatrixXd mass_rigid_;  // M R
  SparseSpdSolver solver_;
  Status status_ = Status::Error("ShiftInvertOp: no shift set");
};

// E / (ρ D²), D the bounding-box diagonal: the scale of the first elastic λ of a compact body;
// a slender one of thickness t has ~(t/D)² of it.
double EigenvalueScale(const FemModel& model) {
  const double diagonal = (model.mesh.rest.rowwise().maxCoeff() - model.mesh.rest.rowwise().minCoeff()).norm();
  return model.material.youngs_modulus / (model.material.density * diagonal * diagonal);
}

}  // namespace

bool ModalAnalysisOptions::IsValid(std::string* why) const {
  std::ostringstream message;
  if (num_modes < 1) {
    message << "ModalAnalysisOptions.num_modes = " << num_modes << " must be ≥ 1";
  } else if (!(tolerance > 0 && tolerance <= 1e-3)) {
    message << "ModalAnalysisOptions.tolerance = " << tolerance << " must lie in (0, 1e-3]";
  } else if (max_iterations < 1) {
    message << "ModalAnalysisOptions.max_iterations = " << max_iterations << " must be ≥ 1";
  } else if (!(relative_shift > 0 && relative_shift < 1)) {
    message << "ModalAnalysisOptions.relative_shift = " << relative_shift << " must lie in (0, 1)";
  } else if (!(rigid_threshold > 0 && rigid_threshold < 1)) {
    message << "ModalAnalysisOptions.rigid_threshold = " << rigid_threshold << " must lie in (0, 1)";
  } else {
    return true;
  }
  if (why != nullptr) *why = message.str();
  return false;
}

StatusOr<LinearModes> ComputeLinearModes(const FemModel& model, const ModalAnalysisOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("modal analysis: " + why);
  const int num_dofs = 3 * model.num_vertices();
  const int r = options.num_modes;
  if (r + kNumRigidModes >= num_dofs) {
    std::ostringstream message;
    message << "modal analysis: ModalAnalysisOptions.num_modes = " << r
            << " plus 6 rigid modes needs more than the mesh's " << num_dofs << " DOFs";
    return Status::Error(message.str());
  }

  LinearModes result;
  const Eigen::VectorXd stiffness_over_mass =
      model.stiffness.diagonal().cwiseQuotient(model.mass.diagonal());
  result.shift = -options.relative_shift * stiffness_over_mass.maxCoeff();

  const Eigen::MatrixXd rigid = RigidModes(model);
  DeflatedShiftInvertOp op(model.stiffness, model.mass, rigid);
  Spectra::SparseSymMatProd<double> mass_op(model.mass);
  // Lanczos subspace: Spectra needs nev < ncv ≤ n; ~2 nev converges in few restarts.
  const int subspace = std::min(num_dofs - kNumRigidModes, std::max(2 * r + 1, r + 20));
  Spectra::SymGEigsShiftSolver<DeflatedShiftInvertOp, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      eigen_solver(op, mass_op, r, subspace, result.shift);
  // A fixed-seed start vector without rigid component (deterministic results).
  std::srand(1);
  Eigen::MatrixXd start = Eigen::MatrixXd::Random(num_dofs, 1);
  ProjectOutRigidModes(model.mass, rigid, &start);
  eigen_solver.init(start.data());
  eigen_solver.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                       Spectra::SortRule::SmallestAlge);
  if (!op.status().ok()) return Status::Error("modal analysis: " + op.status().message());
  result.iterations = static_cast<int>(eigen_solver.num_iterations());
  result.num_operations = static_cast<int>(eigen_solver.num_operations());
  if (eigen_solver.info() != Spectra::CompInfo::Successful) {
    std::ostringstream message;
    message << "modal analysis: Spectra did not converge " << r << " eigenpairs within "
            << "ModalAnalysisOptions.max_iterations = " << options.max_iterations
            << " (tolerance " << options.tolerance << ")";
    return Status::Error(message.str());
  }

  result.eigenvalues = eigen_solver.eigenvalues();  // ascending
  // Zero-energy modes beyond the six rigid ones (disconnected parts, mechanisms) remain in the
  // deflated problem as the lowest eigenvalues; the free body must have none.
  const double zero_limit = options.rigid_threshold * EigenvalueScale(model);
  const int extra_zero_modes = static_cast<int>((result.eigenvalues.array().abs() <= zero_limit).count());
  result.num_rigid_modes = kNumRigidModes + extra_zero_modes;
  if (extra_zero_modes > 0) {
    std::ostringstream message;
    message << "modal analysis: found " << extra_zero_modes << " near-zero eigenvalues (|λ| ≤ " << zero_limit
            << ") besides the 6 rigid-body modes: the mesh is not one connected free body; lowest λ = "
            << result.eigenvalues.head(std::min(r, 8)).transpose();
    return Status::Error(message.str());
  }

  // Spectra's vectors are M-orthonormal and rigid-free to its tolerance; make both exact to
  // round-off (the reduced model separates rigid motion by that condition).
  Eigen::MatrixXd modes = eigen_solver.eigenvectors();
  ProjectOutRigidModes(model.mass, rigid, &modes);
  result.modes = MassGramSchmidt(model.mass, modes, 1e-6);
  if (result.modes.cols() != r)
    return Status::Error("modal analysis: computed modes are linearly dependent after removing rigid motion");
  result.frequencies_hz = result.eigenvalues.cwiseSqrt() / (2.0 * kPi);
  return result;
}

}  // namespace deformplan
