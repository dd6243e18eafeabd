// Per-frame evaluations of a reduced model along a trajectory, computed once per objective
// evaluation point (frames in parallel) and read by every objective term: the vertices each
// frame's terms need, each at the derivative order it needs, and the potential with its
// derivatives (paper §4.3.2, docs/method.md §1: all frames at once, before each evaluation).
#ifndef DEFORMPLAN_CORE_MODEL_FRAME_CACHE_H_
#define DEFORMPLAN_CORE_MODEL_FRAME_CACHE_H_

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// What one frame's terms read: mesh vertices with the highest derivative order any term asks
// of each, and optionally the potential (kNone: P; kFirst: P, ∇P; kFirstAndSecond: P, ∇P, ∇²P).
struct FrameRequest {
  std::map<int, Derivatives> vertices;
  std::optional<Derivatives> potential;
  // Orders a residual-only evaluation reads above the one-lower rule of OneOrderLower (e.g.
  // C_EOM's residual Σ_k (∂v_k/∂p)ᵀ A_k reads ∂v_k with and without Jacobians).
  std::map<int, Derivatives> residual_vertices;

  // Adds `vertex` (or raises its order) / the potential at `order`.
  void Need(int vertex, Derivatives order);
  void Need(const std::vector<int>& vertices, Derivatives order);
  void NeedPotential(Derivatives order);
  // Adds the vertices at `order` for both kinds of evaluation.
  void NeedWithAndWithoutJacobians(const std::vector<int>& vertices, Derivatives order);
};

// The request for a residual-only evaluation: every order one lower (v_j for r = f(v_j),
// ∂v_j for ∂r/∂p), raised to residual_vertices where those ask more.
FrameRequest OneOrderLower(const FrameRequest& request);

// One frame's cached data: the request's vertices in groups by derivative order.
struct FrameEvaluation {
  Eigen::VectorXd configuration;       // p_i (n), the key of the frame.
  std::array<VertexEvaluation, 3> groups;       // Indexed by Derivatives.
  std::array<std::vector<int>, 3> group_vertices;  // The mesh vertices of each group.
  std::optional<Derivatives> potential_order;   // What was cached of the potential.
  double potential = 0.0;              // P(p_i)
  Eigen::VectorXd potential_gradient;  // n, ∇P(p_i) (potential order ≥ kFirst).
  Eigen::MatrixXd potential_hessian;   // n × n, ∇²P(p_i) (order kFirstAndSecond).
};

// Mutable per-solve data over an immutable model; `model` must outlive the cache. Update() is
// not thread-safe; the lookups are, between updates.
class FrameCache {
 public:
  explicit FrameCache(const ReducedModel& model);

  // Evaluates frame i at configurations[i] (n = model.dof() doubles, e.g. a Ceres parameter
  // block) for requests[i], every frame in parallel (TBB), and indexes the frames by value.
  void Update(const std::vector<const double*>& configurations,
              const std::vector<FrameRequest>& requests);
  // The same with the requests of the last two-argument Update (as many configurations): a
  // solver's requests stay fixed over many points, and laying them out (groups, slots) again
  // at each point was a tenth of the update.
  void Update(const std::vector<const double*>& configurations);

  // True if frame i holds configurations[i] for every i (exact equality), i.e. an Update with
  // a request no larger than the last one would recompute the same values.
  bool Holds(const std::vector<const double*>& configurations) const;

  // Answers ReducedModel::EvaluateVertices / Potential exactly as the model would (the model
  // evaluates each vertex independently of the others in a call) when some frame holds
  // configuration p (exact equality) and every vertex / derivative asked for; returns false,
  // leaving the outputs unspecified, otherwise.
  bool EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                        Derivatives derivatives, VertexEvaluation* out) const;
  bool Potential(const Eigen::VectorXd& p, double* potential, Eigen::VectorXd* gradient,
                 Eigen::MatrixXd* hessian) const;

  int num_frames() const { return static_cast<int>(frames_.size()); }
  const ReducedModel& model() const { return model_; }

  // Lookups answered and refused since construction (the fall-back's share shows how well
  // the requests cover what the terms read).
  int64_t hits() const { return hits_; }
  int64_t misses() const { return misses_; }

 private:
  // The frame holding configuration p, or null.
  const FrameEvaluation* Find(const Eigen::VectorXd& p) const;
  // Where vertex j sits in frame i: 3 k + order, k its column in groups[order]; −1 if absent.
  int Slot(int frame, int vertex) const;

  // Lays out frame i's groups and slots for requests[i] (frames_ sized to the requests).
  void SetRequests(const std::vector<FrameRequest>& requests);

  const ReducedModel& model_;
  std::vector<std::optional<Derivatives>> potential_orders_;  // Per frame, of the requests.
  std::vector<FrameEvaluation> frames_;
  std::vector<std::unordered_map<int, int>> slots_;   // Per frame: vertex → Slot().
  std::unordered_multimap<uint64_t, int> index_;      // Hash of p_i → i.
  int64_t updates_ = 0;  // Update count, the key of Find's per-thread memo.
  mutable std::atomic<int64_t> hits_{0}, misses_{0};
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MODEL_FRAME_CACHE_H_
