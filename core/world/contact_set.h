// Dynamic contact sets (§4.3.2, docs/method.md §3): per frame, the surface vertices whose external
// forces enter C_ENV and C_SHUFFLE, updated during the optimization as the body moves.
#ifndef DEFORMPLAN_CORE_WORLD_CONTACT_SET_H_
#define DEFORMPLAN_CORE_WORLD_CONTACT_SET_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/base/unset.h"
#include "core/world/environment.h"

namespace deformplan {

// Both fields mirror scene keys (contact.distance_threshold, contact.force_ratio) and have no
// default here; IsValid rejects kUnset.
struct ContactSetOptions {
  double distance_threshold = kUnset;  // ε1, m: a vertex this close (or penetrating) is a contact; > 0.
  double force_ratio = kUnset;         // ε2: a contact leaves when |f| < ε2 · max|f|; in [0, 1].

  bool IsValid(std::string* why) const;
};

struct ContactSetChange {
  int added = 0;    // (frame, vertex) pairs that entered C_ENV.
  int removed = 0;  // (frame, vertex) pairs that left C_ENV.
};

// Membership rule (paper §4.3.2): with d the signed environment distance and
// F = max over all frames and members of |f_E,j,i|,
//   a member (i, j) leaves C_ENV when d(v_j) > ε1 and |f_E,j,i| < ε2 · F (or F = 0);
//   a non-member enters when d(v_j) ≤ ε1 (found by a BVH query bounded by ε1).
// C_SHUFFLE is then set to C_ENV frame by frame: a loaded contact must not slide.
class ContactSet {
 public:
  // Empty sets for `num_frames` frames of a body with `num_vertices` candidate (surface)
  // vertices. CHECK-fails on invalid options or sizes.
  ContactSet(int num_frames, int num_vertices, const ContactSetOptions& options = {});

  // Applies the rule to every frame (in parallel). positions[i] (3 × V, m) are the vertex
  // positions paired with frame i's forces, i.e. v_j(p_{i+1}) for f_E,i; forces[i] (3 × V, N)
  // are f_E,j,i, zero for non-members.
  ContactSetChange Update(const Environment& environment,
                          const std::vector<Eigen::Matrix3Xd>& positions,
                          const std::vector<Eigen::Matrix3Xd>& forces);

  // Sets C_ENV (and C_SHUFFLE, equal to it) of every frame to `env`, e.g. the sets of a
  // checkpoint (solvers/hybrid_checkpoint.h); fails, changing nothing, unless `env` has one
  // strictly increasing list of vertex indices < num_vertices() per frame.
  Status Restore(const std::vector<std::vector<int>>& env);

  // Sorted vertex indices of C_ENV / C_SHUFFLE at frame i.
  const std::vector<int>& env_members(int frame) const;
  const std::vector<int>& shuffle_members(int frame) const;
  bool InEnv(int frame, int vertex) const;

  int num_frames() const { return static_cast<int>(env_.size()); }
  int num_vertices() const { return num_vertices_; }

 private:
  ContactSetOptions options_;
  int num_vertices_;
  std::vector<std::vector<int>> env_;      // C_ENV per frame.
  std::vector<std::vector<int>> shuffle_;  // C_SHUFFLE per frame.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_CONTACT_SET_H_
