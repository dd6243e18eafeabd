// log.csv of deformplan_optimize: one row per outer iteration (hybrid) or per L-BFGS iteration
// (lbfgs), one home for its columns so that the writer and every reader (deformplan_plot_logs,
// deformplan_bench) agree.
//
// Columns: iteration, total, one per plan term (kAllPlanTerms), dmp_cost, contacts,
// contacts_added, contacts_removed, self_contacts, candidates, tau, qcqp_failures,
// seconds_controller, seconds_forces, seconds_trajectory, seconds_total, and last the quoted
// event text. For lbfgs the columns of the hybrid's phases do not apply and are left empty:
// candidates, qcqp_failures, seconds_controller, seconds_forces, seconds_trajectory.
#ifndef DEFORMPLAN_SOLVERS_OPTIMIZATION_LOG_CSV_H_
#define DEFORMPLAN_SOLVERS_OPTIMIZATION_LOG_CSV_H_

#include <map>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "solvers/plan_result.h"

namespace deformplan {

// `phases`: the hybrid's per-phase columns apply (false for lbfgs: left empty).
std::string OptimizationLogCsv(const std::vector<OuterIterationLog>& log, bool phases);

// The numeric columns of a log.csv by header name, one entry per row; an empty field (a phase
// column of an lbfgs log) reads as NaN so that every column has as many entries as rows. The
// event column is not read. `source` names the text in errors (e.g. its path). Fails on a
// header that is not this format's and on a field that is neither empty nor a number.
using OptimizationLogColumns = std::map<std::string, std::vector<double>>;
StatusOr<OptimizationLogColumns> ParseOptimizationLogCsv(const std::string& text,
                                                         const std::string& source);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_OPTIMIZATION_LOG_CSV_H_
