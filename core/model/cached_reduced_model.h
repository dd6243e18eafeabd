// A ReducedModel that answers from a FrameCache: the objective terms keep calling the model
// interface, and a call at a cached frame configuration copies the cached values instead of
// evaluating the model again.
#ifndef DEFORMPLAN_CORE_MODEL_CACHED_REDUCED_MODEL_H_
#define DEFORMPLAN_CORE_MODEL_CACHED_REDUCED_MODEL_H_

#include <vector>

#include <Eigen/Core>

#include "core/model/frame_cache.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// Results equal the wrapped model's exactly: a call the cache cannot answer (p not a cached
// frame, a vertex or derivative order not cached) falls through to cache.model(). `cache` must
// outlive this object; it may be updated between evaluations but not during one.
class CachedReducedModel final : public ReducedModel {
 public:
  explicit CachedReducedModel(const FrameCache& cache) : cache_(cache) {}

  int num_modes() const override { return cache_.model().num_modes(); }
  int num_vertices() const override { return cache_.model().num_vertices(); }
  const Eigen::VectorXd& vertex_masses() const override { return cache_.model().vertex_masses(); }
  double total_mass() const override { return cache_.model().total_mass(); }

  void EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                        Derivatives derivatives, VertexEvaluation* out) const override;
  double Potential(const Eigen::VectorXd& p, Eigen::VectorXd* gradient,
                   Eigen::MatrixXd* hessian) const override;
  // The wrapped model's (the cache holds no second derivatives of the shape).
  Eigen::MatrixXd ContractShapeHessians(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                                        const Eigen::Matrix3Xd& body_weights) const override {
    return cache_.model().ContractShapeHessians(p, vertices, body_weights);
  }

 private:
  const FrameCache& cache_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_CACHED_REDUCED_MODEL_H_
