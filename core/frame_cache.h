// Per-frame evaluations of a reduced model along a trajectory, computed once per objective
// evaluation point (frames in parallel) and read by every objective term: vertex positions
// with their first and second derivatives for a requested vertex set, and the potential with
// its gradient and Hessian (method.md §1: "compute and store them for all frames in parallel").
#ifndef DEFORMPLAN_CORE_FRAME_CACHE_H_
#define DEFORMPLAN_CORE_FRAME_CACHE_H_

#include <vector>

#include <Eigen/Core>

#include "core/reduced_model.h"

namespace deformplan {

// Everything cached for one frame configuration p_i.
struct FrameEvaluation {
  VertexEvaluation vertices;         // For FrameCache::vertices(), in that order.
  double potential = 0.0;            // P(p_i)
  Eigen::VectorXd potential_gradient;  // n, ∇P(p_i) (when potentials are cached).
  Eigen::MatrixXd potential_hessian;   // n × n, ∇²P(p_i) (when potentials are cached).
};

struct FrameCacheOptions {
  Derivatives derivatives = Derivatives::kFirstAndSecond;  // Vertex derivatives to cache.
  bool cache_potential = true;  // Also P, ∇P and ∇²P per frame.
};

// Mutable per-solve data over an immutable model; `model` must outlive the cache. Update() is
// not thread-safe; the const accessors are once Update() has returned.
class FrameCache {
 public:
  FrameCache(const ReducedModel& model, const FrameCacheOptions& options);

  // The mesh vertices to evaluate in every frame (duplicates are not allowed). Takes effect at
  // the next Update(); may change between updates (dynamic contact sets).
  void SetVertices(std::vector<int> vertices);
  const std::vector<int>& vertices() const { return vertices_; }
  // Index of mesh vertex j in each frame's VertexEvaluation, or −1 if j is not cached.
  int Slot(int vertex) const { return slots_[vertex]; }

  // Evaluates every frame; configurations[i] points at p_i (n = model.dof() doubles), e.g.
  // a Ceres parameter block.
  void Update(const std::vector<const double*>& configurations);
  // The same for an n × F matrix whose column i is p_i.
  void Update(const Eigen::MatrixXd& configurations);

  int num_frames() const { return static_cast<int>(frames_.size()); }
  const FrameEvaluation& frame(int i) const { return frames_[i]; }
  const ReducedModel& model() const { return model_; }

 private:
  const ReducedModel& model_;
  FrameCacheOptions options_;
  std::vector<int> vertices_;
  std::vector<int> slots_;  // V
  std::vector<FrameEvaluation> frames_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_FRAME_CACHE_H_
