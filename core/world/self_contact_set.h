// The self-contact pairs of C_COLL,SELF (docs/method.md §2, §3): per frame of a trajectory, the
// body's surface vertices that come within a search radius of a non-neighbouring part of its
// own surface, found through one refit Embree scene per frame (frames in parallel).
#ifndef DEFORMPLAN_CORE_WORLD_SELF_CONTACT_SET_H_
#define DEFORMPLAN_CORE_WORLD_SELF_CONTACT_SET_H_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

class DeformingSurface;  // core/world/deforming_surface.h; kept out of this header (Embree).

struct SelfContactSetOptions {
  // Pairs are collected up to this distance, m (> 0). Larger than the penalty margin δ, so
  // that pairs the optimizer moves into the margin during one step are already present.
  double search_radius = 0.02;
  // A vertex's own neighbourhood, never paired with it (see DeformingSurfaceOptions).
  int neighbourhood_rings = 2;

  bool IsValid(std::string* why) const;
};

// A surface vertex near a non-neighbouring surface triangle, in model vertex numbering.
struct SelfContactPair {
  int vertex = -1;              // Model vertex j.
  Eigen::Vector3i corners;      // Model vertices t_0..t_2 of the triangle.
  Eigen::Vector3d barycentric;  // Closest point Σ_k β_k v_{t_k} (β ≥ 0, sum 1).
  double distance = 0;          // |v_j − closest point|, m, when found.
};

// Holds one DeformingSurface over the body's boundary vertices for frames 1..T (p_0 is fixed
// and at rest) and keeps it across updates, so each Update refits instead of rebuilding.
class SelfContactSet {
 public:
  // `triangles`: 3 × F boundary triangles of the body in model vertex numbering, outward
  // (e.g. SurfacePatches::triangles); `num_frames`: T. CHECK-fails on invalid options, T < 1,
  // no triangles or corners outside the model.
  SelfContactSet(const ReducedModel& model, const Eigen::Matrix3Xi& triangles, int num_frames,
                 const SelfContactSetOptions& options = {});
  ~SelfContactSet();
  SelfContactSet(const SelfContactSet&) = delete;
  SelfContactSet& operator=(const SelfContactSet&) = delete;

  // Moves frame i's surface to v(p_i) for i = 1..T (frames: n × (T + 1)), refits, and
  // collects each frame's pairs. Frames run in parallel. Returns the total number of pairs.
  int Update(const Eigen::MatrixXd& frames);

  // The pairs of frame i (1 ≤ i ≤ T) from the last Update, by increasing vertex.
  const std::vector<SelfContactPair>& pairs(int frame) const;
  // Every frame's pairs, indexed by frame 0..T (frame 0 has none).
  const std::vector<std::vector<SelfContactPair>>& all_pairs() const { return pairs_; }

 private:
  const ReducedModel& model_;
  SelfContactSetOptions options_;
  std::vector<int> surface_vertices_;  // Model index of each surface vertex, increasing.
  std::unique_ptr<DeformingSurface> surface_;  // Over surface_vertices_ (compact numbering).
  std::vector<std::vector<SelfContactPair>> pairs_;  // T + 1 entries.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_SELF_CONTACT_SET_H_
