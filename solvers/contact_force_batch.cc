#include "solvers/contact_force_batch.h"

#include <tbb/parallel_for.h>

#include <atomic>

namespace deformplan {
namespace {

// A previous solution fits a frame when its forces and multipliers have the frame's sizes
// (3k forces; 3k cone multipliers plus one per linear row).
bool Fits(const QcqpWarmStart& warm, const QcqpProblem& frame) {
  return warm.forces.size() == frame.num_variables() &&
         warm.conic_duals.size() == frame.num_variables() + frame.num_linear_constraints();
}

}  // namespace

StatusOr<ContactForceBatch> ContactForceBatch::Create(const QcqpSettings& settings) {
  if (std::string why; !settings.IsValid(&why)) return Status::Error(why);
  return ContactForceBatch(settings);
}

std::vector<QcqpResult> ContactForceBatch::Solve(const std::vector<QcqpProblem>& frames) {
  const int num_frames = static_cast<int>(frames.size());
  previous_.resize(num_frames);
  std::vector<QcqpResult> results(num_frames);
  std::atomic<int> warm_started{0};
  tbb::parallel_for(0, num_frames, [&](int i) {
    const std::optional<QcqpWarmStart>& previous = previous_[i];
    const bool warm = previous.has_value() && Fits(*previous, frames[i]);
    if (warm) ++warm_started;
    StatusOr<QcqpResult> result =
        SolveQcqp(frames[i], settings_, warm ? &previous.value() : nullptr);
    // Settings were validated in Create and the warm start's sizes just now.
    CHECK(result.ok()) << "frame " << i << ": " << result.status().message();
    results[i] = std::move(result).value();
  });
  for (int i = 0; i < num_frames; ++i) {
    if (results[i].status == QcqpStatus::kSolved)
      previous_[i] = QcqpWarmStart::FromResult(results[i]);
    else
      previous_[i].reset();
  }
  num_warm_started_ = warm_started.load();
  return results;
}

}  // namespace deformplan
