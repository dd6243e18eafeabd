#include "solvers/frame_cache_callback.h"

#include <utility>

#include <glog/logging.h>

namespace deformplan {

FrameCacheCallback::FrameCacheCallback(FrameCache* cache, const Eigen::MatrixXd* frames)
    : cache_(cache), frames_(frames) {
  CHECK(cache != nullptr && frames != nullptr);
}

void FrameCacheCallback::set_requests(std::vector<FrameRequest> requests) {
  CHECK_EQ(static_cast<Eigen::Index>(requests.size()), frames_->cols());
  requests_ = std::move(requests);
  holds_jacobian_orders_ = false;
  laid_out_ = false;
  cache_->Update({}, {});  // Nothing cached matches the new requests.
}

void FrameCacheCallback::PrepareForEvaluation(bool evaluate_jacobians,
                                              bool /*new_evaluation_point*/) {
  // Decided by value rather than by new_evaluation_point, which Problem::Evaluate sets on
  // every call (PlanObjective::TermCosts evaluates each term at one point).
  std::vector<const double*> columns(frames_->cols());
  for (Eigen::Index i = 0; i < frames_->cols(); ++i) columns[i] = frames_->col(i).data();
  if (cache_->Holds(columns) && (holds_jacobian_orders_ || !evaluate_jacobians)) return;
  if (laid_out_) {
    cache_->Update(columns);
  } else {
    cache_->Update(columns, requests_);
    laid_out_ = true;
  }
  holds_jacobian_orders_ = true;
}

}  // namespace deformplan
