// Synthetic contact-force frames for timing the friction solvers: a 10 kg rigid body standing on
// k contacts spread over a 1 m × 1 m bumpy patch (normals tilted up to ~14°, μ ∈ [0.4, 0.8]).
// The objective is the Newton–Euler residual |J f − w|² (J: 6 × 3k maps contact forces to the
// wrench about the centre of mass; w: the wrench of a random acceleration) plus a
// contact-integrity weight 1e-4 |f_j|² per contact (the C_ENV term, docs/method.md §5), so
// H = JᵀJ + 1e-4 I and g = −Jᵀw: in its low-rank form diag(1e-4) + F Fᵀ with F = Jᵀ (3k × 6),
// the form of a P-step frame. A warm solve starts from the solution of the same frame before
// its target wrench moved by 0.1% (a late outer iteration).
#ifndef DEFORMPLAN_TOOLS_BENCH_CONTACT_FRAMES_H_
#define DEFORMPLAN_TOOLS_BENCH_CONTACT_FRAMES_H_

#include <random>
#include <vector>

#include "solvers/pyramid_qp_solver.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_solver.h"

namespace deformplan {

struct ContactFrame {
  QcqpProblem before;  // the previous outer iteration's objective
  QcqpProblem after;   // the one to solve
};

// `count` frames of k contacts from a seed of k (the same frames in either Hessian form).
std::vector<ContactFrame> MakeContactFrames(int k, bool low_rank, int count);

// sides == 0: the QCQP; otherwise the inscribed pyramid QP with that many sides. Default
// settings (tolerances 1e-9).
StatusOr<QcqpResult> SolveContactFrame(const QcqpProblem& problem, int sides,
                                       const QcqpWarmStart* warm);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_BENCH_CONTACT_FRAMES_H_
