#include "core/frame_cache.h"

#include <utility>

#include <glog/logging.h>
#include <tbb/parallel_for.h>

namespace deformplan {

FrameCache::FrameCache(const ReducedModel& model, const FrameCacheOptions& options)
    : model_(model), options_(options), slots_(model.num_vertices(), -1) {}

void FrameCache::SetVertices(std::vector<int> vertices) {
  for (int j : vertices_) slots_[j] = -1;
  vertices_ = std::move(vertices);
  for (int k = 0; k < static_cast<int>(vertices_.size()); ++k) {
    const int j = vertices_[k];
    CHECK(j >= 0 && j < model_.num_vertices()) << "vertex " << j;
    CHECK_EQ(slots_[j], -1) << "vertex " << j << " listed twice";
    slots_[j] = k;
  }
}

void FrameCache::Update(const std::vector<const double*>& configurations) {
  const int n = model_.dof();
  frames_.resize(configurations.size());
  // Frames are independent: one task per frame, each writing only its own FrameEvaluation.
  tbb::parallel_for(0, static_cast<int>(configurations.size()), [&](int i) {
    const Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(configurations[i], n);
    FrameEvaluation& frame = frames_[i];
    model_.EvaluateVertices(p, vertices_, options_.derivatives, &frame.vertices);
    if (options_.cache_potential) {
      frame.potential = model_.Potential(p, &frame.potential_gradient, &frame.potential_hessian);
    }
  });
}

void FrameCache::Update(const Eigen::MatrixXd& configurations) {
  CHECK_EQ(configurations.rows(), model_.dof());
  std::vector<const double*> columns(configurations.cols());
  for (Eigen::Index i = 0; i < configurations.cols(); ++i) columns[i] = configurations.col(i).data();
  Update(columns);
}

}  // namespace deformplan
