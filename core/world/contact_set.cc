#include "core/world/contact_set.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/parallel_for.h>

namespace deformplan {

bool ContactSetOptions::IsValid(std::string* why) const {
  if (!(distance_threshold > 0) || !std::isfinite(distance_threshold)) {
    *why = "distance_threshold (epsilon1) must be finite and > 0, got " +
           std::to_string(distance_threshold);
    return false;
  }
  if (!(force_ratio >= 0 && force_ratio <= 1)) {
    *why = "force_ratio (epsilon2) must be in [0, 1], got " + std::to_string(force_ratio);
    return false;
  }
  return true;
}

ContactSet::ContactSet(int num_frames, int num_vertices, const ContactSetOptions& options)
    : options_(options), num_vertices_(num_vertices), env_(num_frames), shuffle_(num_frames) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  CHECK_GE(num_frames, 1);
  CHECK_GE(num_vertices, 1);
}

ContactSetChange ContactSet::Update(const Environment& environment,
                                    const std::vector<Eigen::Matrix3Xd>& positions,
                                    const std::vector<Eigen::Matrix3Xd>& forces) {
  CHECK_EQ(static_cast<int>(positions.size()), num_frames());
  CHECK_EQ(static_cast<int>(forces.size()), num_frames());
  double max_force = 0;
  for (int i = 0; i < num_frames(); ++i) {
    CHECK_EQ(positions[i].cols(), num_vertices_) << "frame " << i;
    CHECK_EQ(forces[i].cols(), num_vertices_) << "frame " << i;
    for (int j : env_[i]) max_force = std::max(max_force, forces[i].col(j).norm());
  }
  const double force_floor = options_.force_ratio * max_force;
  const double epsilon1 = options_.distance_threshold;

  std::atomic<int> added{0}, removed{0};
  tbb::parallel_for(0, num_frames(), [&](int i) {
    std::vector<bool> member(num_vertices_, false);
    for (int j : env_[i]) member[j] = true;
    std::vector<int> next;
    int frame_added = 0, frame_removed = 0;
    for (int j = 0; j < num_vertices_; ++j) {
      // The query is bounded by ε1: it answers "is d ≤ ε1" and culls everything further.
      const bool near = environment.Query(positions[i].col(j), epsilon1).has_value();
      if (member[j]) {
        // With no force anywhere (max = 0) every force counts as small.
        const bool small_force = max_force == 0 || forces[i].col(j).norm() < force_floor;
        const bool leaves = !near && small_force;
        if (leaves) {
          ++frame_removed;
        } else {
          next.push_back(j);
        }
      } else if (near) {
        ++frame_added;
        next.push_back(j);
      }
    }
    env_[i] = std::move(next);
    shuffle_[i] = env_[i];
    added += frame_added;
    removed += frame_removed;
  });
  return {added.load(), removed.load()};
}

Status ContactSet::Restore(const std::vector<std::vector<int>>& env) {
  if (static_cast<int>(env.size()) != num_frames())
    return Status::Error("contact sets of " + std::to_string(env.size()) + " frames, expected " +
                         std::to_string(num_frames()));
  for (size_t i = 0; i < env.size(); ++i)
    for (size_t k = 0; k < env[i].size(); ++k)
      if (env[i][k] < 0 || env[i][k] >= num_vertices_ || (k > 0 && env[i][k] <= env[i][k - 1]))
        return Status::Error("the contact set of frame " + std::to_string(i) +
                             " is not increasing vertex indices below " +
                             std::to_string(num_vertices_));
  env_ = env;
  shuffle_ = env;
  return Status::Ok();
}

const std::vector<int>& ContactSet::env_members(int frame) const {
  CHECK(frame >= 0 && frame < num_frames()) << "frame " << frame;
  return env_[frame];
}

const std::vector<int>& ContactSet::shuffle_members(int frame) const {
  CHECK(frame >= 0 && frame < num_frames()) << "frame " << frame;
  return shuffle_[frame];
}

bool ContactSet::InEnv(int frame, int vertex) const {
  const std::vector<int>& members = env_members(frame);
  return std::binary_search(members.begin(), members.end(), vertex);
}

}  // namespace deformplan
