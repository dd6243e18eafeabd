#include "core/math/nnls.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace deformplan {
namespace {

// The unconstrained minimizer of ½ xᵀGx − hᵀx over the passive entries (others zero). A ridge
// of 1e-13 × the largest diagonal keeps the factorization defined when passive columns are
// (numerically) dependent, e.g. duplicated items, at a negligible bias.
Eigen::VectorXd SolvePassive(const Eigen::MatrixXd& gram, const Eigen::VectorXd& h,
                             const std::vector<bool>& passive) {
  std::vector<int> index;
  for (int i = 0; i < static_cast<int>(passive.size()); ++i)
    if (passive[i]) index.push_back(i);
  const int p = static_cast<int>(index.size());
  Eigen::MatrixXd g_pp(p, p);
  Eigen::VectorXd h_p(p);
  for (int a = 0; a < p; ++a) {
    h_p(a) = h(index[a]);
    for (int b = 0; b < p; ++b) g_pp(a, b) = gram(index[a], index[b]);
  }
  const double ridge = 1e-13 * std::max(1e-300, g_pp.diagonal().maxCoeff());
  g_pp.diagonal().array() += ridge;
  const Eigen::VectorXd z_p = g_pp.ldlt().solve(h_p);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(h.size());
  for (int a = 0; a < p; ++a) z(index[a]) = z_p(a);
  return z;
}

}  // namespace

NnlsSummary SolveNnlsNormal(const Eigen::MatrixXd& gram, const Eigen::VectorXd& h,
                            Eigen::VectorXd* x, double kkt_tolerance) {
  const int m = static_cast<int>(h.size());
  CHECK(gram.rows() == m && gram.cols() == m) << "Gram matrix must be " << m << " × " << m;
  CHECK(x != nullptr && x->size() == m) << "x must hold a warm start of size " << m;
  CHECK_GE(kkt_tolerance, 0.0);
  *x = x->cwiseMax(0.0);
  std::vector<bool> passive(m), blocked(m, false);
  for (int i = 0; i < m; ++i) passive[i] = (*x)(i) > 0;

  NnlsSummary summary;
  const int max_iterations = 3 * m + 10;
  int just_added = -1;
  for (; summary.iterations < max_iterations; ++summary.iterations) {
    // Move x towards the passive-set minimizer, dropping the entries that would turn negative,
    // until that minimizer is strictly feasible.
    bool first_step = true;
    while (std::find(passive.begin(), passive.end(), true) != passive.end()) {
      const Eigen::VectorXd z = SolvePassive(gram, h, passive);
      double alpha = 1.0;
      int blocking = -1;
      for (int i = 0; i < m; ++i) {
        if (!passive[i] || z(i) > 0) continue;
        const double step = (*x)(i) / ((*x)(i)-z(i));
        if (step < alpha) alpha = step, blocking = i;
      }
      if (blocking < 0) {
        *x = z;
        break;
      }
      // A just-added entry that the solve wants negative is a numerical tie (its gradient was
      // barely positive, e.g. a duplicate column): exclude it instead of cycling on it.
      if (first_step && blocking == just_added) blocked[just_added] = true;
      *x += alpha * (z - *x);
      (*x)(blocking) = 0.0;
      for (int i = 0; i < m; ++i)
        if (passive[i] && (*x)(i) <= 0) passive[i] = false, (*x)(i) = 0.0;
      first_step = false;
    }
    const Eigen::VectorXd gradient = h - gram * *x;
    int best = -1;
    for (int i = 0; i < m; ++i)
      if (!passive[i] && !blocked[i] && (best < 0 || gradient(i) > gradient(best))) best = i;
    if (best < 0 || gradient(best) <= kkt_tolerance) {
      summary.converged = true;
      break;
    }
    if (just_added >= 0 && !blocked[just_added]) std::fill(blocked.begin(), blocked.end(), false);
    passive[best] = true;
    just_added = best;
  }
  return summary;
}

Eigen::VectorXd SolveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                          NnlsSummary* summary) {
  CHECK_EQ(a.rows(), b.size());
  const Eigen::MatrixXd gram = a.transpose() * a;
  const Eigen::VectorXd h = a.transpose() * b;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.cols());
  const NnlsSummary s = SolveNnlsNormal(gram, h, &x);
  if (summary != nullptr) *summary = s;
  return x;
}

NnlsSummary SolveNonNegativeLassoCd(const Eigen::MatrixXd& a, const std::vector<int>& columns,
                                    double lambda, const Eigen::VectorXd& penalty, int max_sweeps,
                                    double step_tolerance, Eigen::VectorXd* x,
                                    Eigen::VectorXd* residual) {
  CHECK(x != nullptr && residual != nullptr);
  CHECK_EQ(x->size(), a.cols());
  CHECK_EQ(penalty.size(), a.cols());
  CHECK_EQ(residual->size(), a.rows());
  CHECK_GE(lambda, 0.0);
  NnlsSummary summary;
  for (; summary.iterations < max_sweeps;) {
    double largest_step = 0.0;
    for (const int k : columns) {
      // Exact minimization along coordinate k: with |a_k| = 1 the unconstrained minimizer is
      // x_k + a_kᵀr − λ penalty_k, clipped at zero.
      const double old_value = (*x)(k);
      const double new_value =
          std::max(0.0, old_value + a.col(k).dot(*residual) - lambda * penalty(k));
      if (new_value == old_value) continue;
      residual->noalias() -= (new_value - old_value) * a.col(k);
      (*x)(k) = new_value;
      largest_step = std::max(largest_step, std::abs(new_value - old_value));
    }
    ++summary.iterations;
    if (largest_step <= step_tolerance) {
      summary.converged = true;
      break;
    }
  }
  return summary;
}

}  // namespace deformplan
