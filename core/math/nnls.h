// Small dense non-negative least squares and non-negative Lasso solvers (Eigen only).
#ifndef DEFORMPLAN_CORE_MATH_NNLS_H_
#define DEFORMPLAN_CORE_MATH_NNLS_H_

#include <Eigen/Core>
#include <vector>

namespace deformplan {

// What a non-negative solve ended with.
struct NnlsSummary {
  int iterations = 0;      // NNLS: passive-set changes; Lasso: coordinate sweeps.
  bool converged = false;  // The optimality (KKT) conditions hold to the solver's tolerance.
};

// min_{x ≥ 0} ½ xᵀ G x − hᵀ x, i.e. min_{x ≥ 0} ½ |A x − b|² given the normal equations
// G = AᵀA (m × m, symmetric positive semi-definite) and h = Aᵀb (m). Lawson–Hanson active set
// method. `x` holds a non-negative warm start on entry (its positive entries seed the passive
// set; pass zeros for a cold start) and the solution on exit. Working on the Gram matrix lets a
// caller that grows the column set one at a time (greedy cubature) update G incrementally.
// Converged when every zero entry has gradient hᵢ − (G x)ᵢ ≤ `kkt_tolerance`.
NnlsSummary SolveNnlsNormal(const Eigen::MatrixXd& gram, const Eigen::VectorXd& h,
                            Eigen::VectorXd* x, double kkt_tolerance = 1e-10);

// Convenience form: min_{x ≥ 0} |A x − b|, A n × m, cold start. Returns x (m).
Eigen::VectorXd SolveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                          NnlsSummary* summary = nullptr);

// Non-negative weighted Lasso over a subset of the columns of A (n × K) whose columns have unit
// norm:  min_{x ≥ 0} ½ |b − A x|² + λ Σ_k penalty_k x_k, restricted to the columns listed in
// `columns` (entries of x outside it stay zero). Cyclic coordinate descent; `residual` (n) must
// equal b − A x on entry (warm start) and is kept equal to it. Stops when a sweep moves no
// coordinate by more than `step_tolerance`, or after `max_sweeps` sweeps.
NnlsSummary SolveNonNegativeLassoCd(const Eigen::MatrixXd& a, const std::vector<int>& columns,
                                    double lambda, const Eigen::VectorXd& penalty, int max_sweeps,
                                    double step_tolerance, Eigen::VectorXd* x,
                                    Eigen::VectorXd* residual);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MATH_NNLS_H_
