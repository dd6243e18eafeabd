// Per-frame contact-force solver: a primal-dual interior-point method for the friction-cone QCQP
// (see QcqpProblem), with Nesterov–Todd scaling, Mehrotra predictor-corrector steps and a
// homogeneous self-dual embedding, so infeasible and unbounded problems end in a certificate.
#ifndef DEFORMPLAN_SOLVERS_QCQP_SOLVER_H_
#define DEFORMPLAN_SOLVERS_QCQP_SOLVER_H_

#include <Eigen/Core>
#include <string>

#include "core/base/status.h"
#include "solvers/qcqp_cone_program.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_settings.h"

namespace deformplan {

// How a solve ended. Setup errors (bad problem, settings or warm start) are a Status instead.
enum class QcqpStatus {
  kSolved,         // Primal residual, dual residual and gap are below their tolerances.
  kMaxIterations,  // settings.max_iterations Newton steps without meeting another rule.
  kPrimalInfeasible,  // A certificate z in the cone with |Gᵀz|∞ ≤ ε (−hᵀz): no feasible f has
                      // |f|₁ < 1/ε (ε = infeasibility_tolerance). `forces` is not meaningful.
  kDualInfeasible,  // A ray d with |H d|∞ and the cone violation of d both ≤ ε (−gᵀd): the
                    // objective is unbounded below along d (H only semidefinite).
  kNumericalError,  // The KKT matrix did not factor, the step fell below min_step_length, or
                    // an iterate became non-finite.
};
const char* ToString(QcqpStatus status);

struct QcqpResult {
  QcqpStatus status = QcqpStatus::kNumericalError;
  Eigen::VectorXd forces;  // 3k: f, world frame (the last iterate if not kSolved).
  // 3 × k: w_j, the multiplier of contact j's cone in the world frame. At a solution
  // H f + g − (w_1, …, w_k) + Aᵀ y = 0, each w_j lies in the dual cone of contact j's cone and
  // w_jᵀ f_j = 0.
  Eigen::Matrix3Xd contact_duals;
  Eigen::VectorXd linear_duals;  // m: y ≥ 0, y_i (b − A f)_i = 0.
  Eigen::VectorXd conic_duals;   // The method's own multipliers, kept for warm starts.
  double objective = 0;          // ½ fᵀ H f + gᵀ f.
  int iterations = 0;            // Newton steps taken.
  // KKT residuals at the returned point (all infinity norms):
  double primal_residual = 0;  // Cone and linear constraint violation.
  double dual_residual = 0;    // Stationarity: |H f + g − w + Aᵀ y|∞.
  double duality_gap = 0;      // |primal objective − dual objective|.

  std::string BriefReport() const;
};

// A starting point taken from an earlier solve of a problem with the same contacts and rows.
struct QcqpWarmStart {
  Eigen::VectorXd forces;       // 3k
  Eigen::VectorXd conic_duals;  // as in QcqpResult

  static QcqpWarmStart FromResult(const QcqpResult& result);
};

// Solves `problem`. Errors (as Status) only for invalid settings or a warm start of the wrong
// size; every numerical outcome is a QcqpStatus in the result. `warm_start` may be null (cold).
StatusOr<QcqpResult> SolveQcqp(const QcqpProblem& problem, const QcqpSettings& settings,
                               const QcqpWarmStart* warm_start = nullptr);

// The interior-point method itself, for any ConeProgram (the pyramid QP uses it too).
StatusOr<QcqpResult> SolveConeProgram(const ConeProgram& program, const QcqpSettings& settings,
                                      const QcqpWarmStart* warm_start);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_QCQP_SOLVER_H_
