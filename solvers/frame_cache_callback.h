// Fills a FrameCache before Ceres evaluates the objective: the bridge between the solver's
// evaluation points and the per-frame cache the terms read (through CachedReducedModel).
#ifndef DEFORMPLAN_SOLVERS_FRAME_CACHE_CALLBACK_H_
#define DEFORMPLAN_SOLVERS_FRAME_CACHE_CALLBACK_H_

#include <vector>

#include <ceres/evaluation_callback.h>
#include <Eigen/Core>

#include "core/model/frame_cache.h"

namespace deformplan {

// Install as Problem::Options::evaluation_callback. Ceres calls PrepareForEvaluation with the
// evaluation point in the user's parameter blocks (the columns of *frames) and keeps them
// fixed until the cost functions have run (ceres/evaluation_callback.h); Problem::Evaluate
// calls it too. `cache` and `frames` (n × F) must outlive the callback.
class FrameCacheCallback final : public ceres::EvaluationCallback {
 public:
  FrameCacheCallback(FrameCache* cache, const Eigen::MatrixXd* frames);

  // What frame i's terms read when Jacobians are evaluated (F entries). Every new point is
  // filled at these orders, so LM's accepted trial point is not evaluated again for its
  // Jacobian.
  void set_requests(std::vector<FrameRequest> requests);

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;

 private:
  FrameCache* cache_;
  const Eigen::MatrixXd* frames_;
  std::vector<FrameRequest> requests_;
  bool holds_jacobian_orders_ = false;  // The cache was last filled for Jacobians.
  bool laid_out_ = false;  // The cache holds requests_' layout (FrameCache::Update).
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_FRAME_CACHE_CALLBACK_H_
