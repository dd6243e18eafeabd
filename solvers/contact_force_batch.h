// The f_E step of the hybrid optimizer (docs/method.md §5.3): every frame's contact-force
// QCQP, frames in parallel, each warm-started from its solution in the previous outer iteration.
#ifndef DEFORMPLAN_SOLVERS_CONTACT_FORCE_BATCH_H_
#define DEFORMPLAN_SOLVERS_CONTACT_FORCE_BATCH_H_

#include <optional>
#include <utility>
#include <vector>

#include "core/base/status.h"
#include "solvers/qcqp_problem.h"
#include "solvers/qcqp_settings.h"
#include "solvers/qcqp_solver.h"

namespace deformplan {

class ContactForceBatch {
 public:
  // Errors when `settings` is invalid (the message names the field).
  static StatusOr<ContactForceBatch> Create(const QcqpSettings& settings);

  // Solves frames[i] for every i in parallel (TBB). Frame i starts from its result of the
  // previous call when that was kSolved and the frame still has the same number of contacts and
  // linear rows; otherwise cold. Returns one result per frame, in order.
  std::vector<QcqpResult> Solve(const std::vector<QcqpProblem>& frames);

  // Frames that started warm in the last Solve.
  int num_warm_started() const { return num_warm_started_; }
  // The previous solutions by frame (empty before the first Solve), and their replacement by
  // a checkpoint's (solvers/hybrid_checkpoint.h); a warm start that does not fit its frame's
  // problem is ignored by Solve, as after a change of the contact set.
  const std::vector<std::optional<QcqpWarmStart>>& warm_starts() const { return previous_; }
  void RestoreWarmStarts(std::vector<std::optional<QcqpWarmStart>> warm_starts) {
    previous_ = std::move(warm_starts);
  }
  // Forgets all previous solutions (e.g. after the contact sets changed everywhere).
  void Reset() { previous_.clear(); }

 private:
  explicit ContactForceBatch(const QcqpSettings& settings) : settings_(settings) {}

  QcqpSettings settings_;
  std::vector<std::optional<QcqpWarmStart>> previous_;  // per frame, from the last Solve
  int num_warm_started_ = 0;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTACT_FORCE_BATCH_H_
