// The hybrid optimizer's W-step (docs/method.md §5.2): fit the DMP to the current control forces,
// min_W C_DMP(W) = Σ_i |q_i − D(t_i; W)|², by L-BFGS.
#ifndef DEFORMPLAN_SOLVERS_DMP_FIT_H_
#define DEFORMPLAN_SOLVERS_DMP_FIT_H_

#include <Eigen/Core>

#include "core/control/dmp.h"
#include "core/base/status.h"
#include "solvers/lbfgs_minimizer.h"
#include "solvers/minimizer_summary.h"

namespace deformplan {

// C_DMP(W) for targets (T × r, row i = q_iᵀ) at times (T); with its gradient (num_parameters())
// when `gradient` is non-null. CHECKs the sizes (FitDmp validates user input first).
double DmpFitCost(const Dmp& dmp, const Eigen::MatrixXd& targets, const Eigen::VectorXd& times,
                  const Eigen::Ref<const Eigen::VectorXd>& w, Eigen::VectorXd* gradient);

// Sets the output weights β of *w to their least-squares optimum for its α, μ (and τ): D is
// linear in β, D(t_i) = Σ_n β_n φ_n(t_i), so with Φ the T × N basis matrix the optimum
// solves min |targets − Φ Bᵀ|² (B = [β_0 … β_{N−1}], minimum-norm where Φ is rank deficient).
// C_DMP never increases. CHECKs the sizes.
void SolveDmpOutputWeights(const Dmp& dmp, const Eigen::MatrixXd& targets,
                           const Eigen::VectorXd& times, Eigen::VectorXd* w);

// Runs L-BFGS on C_DMP from *w (updated in place), with β solved exactly before and after (L-BFGS
// alone needs many iterations for the β block, which is a linear least-squares problem; a few
// iterations from an arbitrary W then leave most of the controls unfitted). Fails, naming the argument, when targets is
// not T × r with r = dmp.num_outputs(), times is not T long, T = 0, or *w has the wrong size.
StatusOr<MinimizerSummary> FitDmp(const Dmp& dmp, const Eigen::MatrixXd& targets,
                                  const Eigen::VectorXd& times, const LbfgsOptions& options,
                                  Eigen::VectorXd* w);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_DMP_FIT_H_
