#include "core/math/sparse_spd_solver.h"

#include <sstream>

#include <Eigen/SparseCholesky>
#ifdef DEFORMPLAN_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace deformplan {

struct SparseSpdSolver::Factorization {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
#ifdef DEFORMPLAN_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholmod;
#endif
};

bool SparseSpdSolver::HasCholmod() {
#ifdef DEFORMPLAN_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

SparseSpdSolver::SparseSpdSolver(Backend backend) : backend_(backend) {}
SparseSpdSolver::~SparseSpdSolver() = default;
SparseSpdSolver::SparseSpdSolver(SparseSpdSolver&&) noexcept = default;
SparseSpdSolver& SparseSpdSolver::operator=(SparseSpdSolver&&) noexcept = default;

Status SparseSpdSolver::Factor(const Eigen::SparseMatrix<double>& a) {
  if (a.rows() != a.cols() || a.rows() == 0) {
    std::ostringstream why;
    why << "SparseSpdSolver: matrix is " << a.rows() << " × " << a.cols() << ", need square, non-empty";
    return Status::Error(why.str());
  }
  factorization_ = std::make_unique<Factorization>();
  rows_ = static_cast<int>(a.rows());
  uses_cholmod_ = HasCholmod() && (backend_ == Backend::kCholmod ||
                                   (backend_ == Backend::kAuto && rows_ >= kAutoCholmodMinRows));
  bool positive_definite = false;
#ifdef DEFORMPLAN_HAVE_CHOLMOD
  if (uses_cholmod_) {
    factorization_->cholmod.compute(a);
    positive_definite = factorization_->cholmod.info() == Eigen::Success;
  }
#endif
  if (!uses_cholmod_) {
    factorization_->ldlt.compute(a);
    positive_definite = factorization_->ldlt.info() == Eigen::Success &&
                        (factorization_->ldlt.vectorD().array() > 0).all();
  }
  if (!positive_definite) {
    factorization_.reset();
    std::ostringstream why;
    why << "SparseSpdSolver: the " << rows_ << " × " << rows_ << " matrix is not numerically positive definite ("
        << (uses_cholmod_ ? "CHOLMOD" : "SimplicialLDLT") << ")";
    return Status::Error(why.str());
  }
  return Status::Ok();
}

Eigen::MatrixXd SparseSpdSolver::Solve(const Eigen::MatrixXd& b) const {
  CHECK(factorization_ != nullptr) << "SparseSpdSolver::Solve before a successful Factor";
  CHECK_EQ(b.rows(), rows_);
#ifdef DEFORMPLAN_HAVE_CHOLMOD
  if (uses_cholmod_) return factorization_->cholmod.solve(b);
#endif
  return factorization_->ldlt.solve(b);
}

}  // namespace deformplan
