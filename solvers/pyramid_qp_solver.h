// Baseline contact-force solver: the friction cone linearized to an inscribed pyramid, solved as
// a QP by the same interior-point method as the QCQP (so a comparison isolates the cone model).
#ifndef DEFORMPLAN_SOLVERS_PYRAMID_QP_SOLVER_H_
#define DEFORMPLAN_SOLVERS_PYRAMID_QP_SOLVER_H_

#include <string>

#include "core/base/status.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_settings.h"
#include "solvers/qcqp_solver.h"

namespace deformplan {

struct PyramidQpSettings {
  // Facets per contact: the pyramid's vertices lie on the cone (inscribed), so its facets are
  // d_iᵀ f_t ≤ μ cos(π/m) nᵀf with d_i the tangent direction at angle (2i + 1)π/m; m ≥ 3.
  int num_sides = 8;
  QcqpSettings interior_point;  // tolerances and iteration limits of the QP solve

  bool IsValid(std::string* why) const;
};

// Solves `problem` with each friction cone replaced by its inscribed m-sided pyramid (m linear
// rows per contact instead of one second-order cone). Same result layout as SolveQcqp: w_j is
// the pyramid rows' combined multiplier in the world frame; conic_duals has m entries per
// contact, then one per linear row. Errors only for invalid settings or warm start.
StatusOr<QcqpResult> SolvePyramidQp(const QcqpProblem& problem, const PyramidQpSettings& settings,
                                    const QcqpWarmStart* warm_start = nullptr);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PYRAMID_QP_SOLVER_H_
