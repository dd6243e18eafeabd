// The W-step of the hybrid optimizer (method.md §5.2): fit the DMP to the current control forces,
// min_W C_DMP(W) = Σ_i |q_i − D(t_i; W)|², by L-BFGS.
#ifndef DEFORMPLAN_SOLVERS_DMP_FIT_H_
#define DEFORMPLAN_SOLVERS_DMP_FIT_H_

#include <Eigen/Core>

#include "core/dmp.h"
#include "core/status.h"
#include "solvers/lbfgs_minimizer.h"
#include "solvers/minimizer_summary.h"

namespace deformplan {

// C_DMP(W) for targets (T × r, row i = q_iᵀ) at times (T); with its gradient (num_parameters())
// when `gradient` is non-null. CHECKs the sizes (FitDmp validates user input first).
double DmpFitCost(const Dmp& dmp, const Eigen::MatrixXd& targets, const Eigen::VectorXd& times,
                  const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::VectorXd* gradient);

// Runs L-BFGS on C_DMP from *w (updated in place). Fails, naming the argument, when targets is
// not T × r with r = dmp.num_outputs(), times is not T long, T = 0, or *w has the wrong size.
StatusOr<MinimizerSummary> FitDmp(const Dmp& dmp, const Eigen::MatrixXd& targets,
                                  const Eigen::VectorXd& times, const LbfgsOptions& options,
                                  Eigen::VectorXd* w);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_DMP_FIT_H_
