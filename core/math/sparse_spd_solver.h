// A factor-once, solve-many sparse symmetric positive definite solver: CHOLMOD's supernodal
// Cholesky when the build has SuiteSparse (fastest above a few thousand rows), Eigen's
// SimplicialLDLT otherwise. Shared by the modal analysis and the modal derivatives.
#ifndef DEFORMPLAN_CORE_MATH_SPARSE_SPD_SOLVER_H_
#define DEFORMPLAN_CORE_MATH_SPARSE_SPD_SOLVER_H_

#include <memory>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/base/status.h"

namespace deformplan {

class SparseSpdSolver {
 public:
  enum class Backend {
    kAuto,            // CHOLMOD from kAutoCholmodMinRows rows on (if available), else Eigen.
    kCholmod,         // SuiteSparse CHOLMOD supernodal LLᵀ; falls back to Eigen if not built.
    kSimplicialLdlt,  // Eigen::SimplicialLDLT.
  };
  // Below this size Eigen's factorization is about as fast and avoids CHOLMOD's setup.
  static constexpr int kAutoCholmodMinRows = 5000;
  // True if this build links CHOLMOD.
  static bool HasCholmod();

  explicit SparseSpdSolver(Backend backend = Backend::kAuto);
  ~SparseSpdSolver();
  SparseSpdSolver(SparseSpdSolver&&) noexcept;
  SparseSpdSolver& operator=(SparseSpdSolver&&) noexcept;

  // Factors the n × n symmetric matrix `a` (both triangles stored; the lower one is read).
  // Fails if `a` is not square or not numerically positive definite.
  Status Factor(const Eigen::SparseMatrix<double>& a);

  // A⁻¹ b for an n × k right-hand side; requires a successful Factor.
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;

  int rows() const { return rows_; }
  // Whether the last Factor used CHOLMOD.
  bool uses_cholmod() const { return uses_cholmod_; }

 private:
  struct Factorization;
  Backend backend_;
  int rows_ = 0;
  bool uses_cholmod_ = false;
  std::unique_ptr<Factorization> factorization_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MATH_SPARSE_SPD_SOLVER_H_
