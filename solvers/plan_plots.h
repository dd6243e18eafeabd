// The two plots deformplan_optimize writes at the end of a run: every cost term per outer
// iteration (plot_costs.svg, the columns of log.csv) and the controller's control-force
// magnitude over time (plot_controls.svg).
#ifndef DEFORMPLAN_SOLVERS_PLAN_PLOTS_H_
#define DEFORMPLAN_SOLVERS_PLAN_PLOTS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "solvers/plan_result.h"

namespace deformplan {

// The total cost C, C_DMP and every PlanTerm against the outer iteration, on a log scale
// (terms that are zero in every iteration are named, not drawn).
std::string CostPlotSvg(const std::vector<OuterIterationLog>& log);

// |D(t_i; W)| against t_i = i h for the r × T `dmp_targets` (PlanState::dmp_targets): the
// magnitude of the generalized control force on u that the open-loop controller applies,
// to which the plan's q_i are fitted (their distance is C_DMP). CHECKs h > 0.
std::string ControlPlotSvg(const Eigen::MatrixXd& dmp_targets, double time_step);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PLAN_PLOTS_H_
