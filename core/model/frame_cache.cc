#include "core/model/frame_cache.h"

#include <cstring>

#include <glog/logging.h>
#include <tbb/parallel_for.h>

namespace deformplan {
namespace {

int Order(Derivatives d) { return static_cast<int>(d); }

// FNV-1a over the 64-bit words of p (not its bytes: every term's lookup hashes a
// configuration, and per byte that was 3% of a P-step), each word first scrambled by
// SplitMix64's finalizer so that nearby doubles spread. Equal vectors hash equally (−0 and +0
// differ, which only costs a miss).
uint64_t HashConfiguration(const double* p, int n) {
  uint64_t hash = 14695981039346656037ull;
  for (int i = 0; i < n; ++i) {
    uint64_t word;
    std::memcpy(&word, p + i, sizeof word);
    word ^= word >> 30;
    word *= 0xbf58476d1ce4e5b9ull;
    word ^= word >> 27;
    word *= 0x94d049bb133111ebull;
    word ^= word >> 31;
    hash ^= word;
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

void FrameRequest::Need(int vertex, Derivatives order) {
  auto [it, inserted] = vertices.emplace(vertex, order);
  if (!inserted && Order(order) > Order(it->second)) it->second = order;
}

void FrameRequest::Need(const std::vector<int>& list, Derivatives order) {
  for (int j : list) Need(j, order);
}

void FrameRequest::NeedPotential(Derivatives order) {
  if (!potential || Order(order) > Order(*potential)) potential = order;
}

void FrameRequest::NeedWithAndWithoutJacobians(const std::vector<int>& list, Derivatives order) {
  Need(list, order);
  for (int j : list) {
    auto [it, inserted] = residual_vertices.emplace(j, order);
    if (!inserted && Order(order) > Order(it->second)) it->second = order;
  }
}

FrameRequest OneOrderLower(const FrameRequest& request) {
  auto lower = [](Derivatives d) {
    return d == Derivatives::kFirstAndSecond ? Derivatives::kFirst : Derivatives::kNone;
  };
  FrameRequest out;
  for (const auto& [vertex, order] : request.vertices) out.vertices.emplace(vertex, lower(order));
  for (const auto& [vertex, order] : request.residual_vertices) out.Need(vertex, order);
  if (request.potential) out.potential = lower(*request.potential);
  return out;
}

FrameCache::FrameCache(const ReducedModel& model) : model_(model) {}

void FrameCache::SetRequests(const std::vector<FrameRequest>& requests) {
  const int num_frames = static_cast<int>(requests.size());
  frames_.resize(num_frames);
  slots_.resize(num_frames);
  potential_orders_.resize(num_frames);
  for (int i = 0; i < num_frames; ++i) {
    FrameEvaluation& frame = frames_[i];
    std::unordered_map<int, int>& slots = slots_[i];
    slots.clear();
    for (std::vector<int>& group : frame.group_vertices) group.clear();
    for (const auto& [vertex, order] : requests[i].vertices) {
      CHECK(vertex >= 0 && vertex < model_.num_vertices()) << "vertex " << vertex;
      std::vector<int>& group = frame.group_vertices[Order(order)];
      slots[vertex] = 3 * static_cast<int>(group.size()) + Order(order);
      group.push_back(vertex);
    }
    potential_orders_[i] = requests[i].potential;
  }
}

void FrameCache::Update(const std::vector<const double*>& configurations,
                        const std::vector<FrameRequest>& requests) {
  CHECK_EQ(configurations.size(), requests.size());
  SetRequests(requests);
  Update(configurations);
}

void FrameCache::Update(const std::vector<const double*>& configurations) {
  CHECK_EQ(configurations.size(), frames_.size()) << "FrameCache: requests not set";
  const int n = model_.dof(), num_frames = static_cast<int>(configurations.size());
  // Frames are independent: one task per frame, each writing only its own entries.
  tbb::parallel_for(0, num_frames, [&](int i) {
    FrameEvaluation& frame = frames_[i];
    frame.configuration = Eigen::Map<const Eigen::VectorXd>(configurations[i], n);
    // Highest order first: a model that memoizes its per-configuration work (RsFastPath)
    // then serves the lower orders from it.
    for (int order = 2; order >= 0; --order) {
      if (frame.group_vertices[order].empty()) {
        frame.groups[order] = VertexEvaluation();
        continue;
      }
      model_.EvaluateVertices(frame.configuration, frame.group_vertices[order],
                              static_cast<Derivatives>(order), &frame.groups[order]);
    }
    frame.potential_order = potential_orders_[i];
    if (frame.potential_order) {
      const int order = Order(*frame.potential_order);
      frame.potential = model_.Potential(frame.configuration,
                                         order >= 1 ? &frame.potential_gradient : nullptr,
                                         order == 2 ? &frame.potential_hessian : nullptr);
    }
  });
  index_.clear();
  for (int i = 0; i < num_frames; ++i)
    index_.emplace(HashConfiguration(configurations[i], n), i);
  ++updates_;
}

bool FrameCache::Holds(const std::vector<const double*>& configurations) const {
  if (configurations.size() != frames_.size()) return false;
  const size_t bytes = model_.dof() * sizeof(double);
  for (size_t i = 0; i < frames_.size(); ++i)
    if (std::memcmp(frames_[i].configuration.data(), configurations[i], bytes) != 0) return false;
  return true;
}

const FrameEvaluation* FrameCache::Find(const Eigen::VectorXd& p) const {
  if (p.size() != model_.dof()) return nullptr;
  // Terms are evaluated block after block, and most consecutive lookups (a frame's collision
  // candidates) ask for the same frame: compare with the thread's last answer before hashing.
  // The configuration comparison makes the answer right; the key (this cache, its update
  // count) only skips it when the memo is from elsewhere.
  struct LastFound {
    const FrameCache* cache = nullptr;
    int64_t update = -1;
    int frame = -1;
  };
  thread_local LastFound last;
  if (last.cache == this && last.update == updates_ && last.frame < num_frames() &&
      frames_[last.frame].configuration == p)
    return &frames_[last.frame];
  const auto [begin, end] = index_.equal_range(HashConfiguration(p.data(), model_.dof()));
  for (auto it = begin; it != end; ++it) {
    if (frames_[it->second].configuration == p) {
      last = {this, updates_, it->second};
      return &frames_[it->second];
    }
  }
  return nullptr;
}

int FrameCache::Slot(int frame, int vertex) const {
  const auto it = slots_[frame].find(vertex);
  return it == slots_[frame].end() ? -1 : it->second;
}

bool FrameCache::EvaluateVertices(const Eigen::VectorXd& p, const std::vector<int>& vertices,
                                  Derivatives derivatives, VertexEvaluation* out) const {
  const FrameEvaluation* frame = Find(p);
  const int wanted = Order(derivatives);
  thread_local std::vector<int> slots;  // Per-thread scratch: no allocation per lookup.
  slots.resize(vertices.size());
  for (size_t a = 0; frame != nullptr && a < vertices.size(); ++a) {
    slots[a] = Slot(static_cast<int>(frame - frames_.data()), vertices[a]);
    if (slots[a] < 0 || slots[a] % 3 < wanted) frame = nullptr;
  }
  if (frame == nullptr) {
    ++misses_;
    return false;
  }
  ++hits_;
  const int k = static_cast<int>(vertices.size());
  out->positions.resize(3, k);
  out->jacobians.resize(wanted >= 1 ? k : 0);
  out->hessians.resize(wanted == 2 ? k : 0);
  for (int a = 0; a < k; ++a) {
    const VertexEvaluation& group = frame->groups[slots[a] % 3];
    const int column = slots[a] / 3;
    out->positions.col(a) = group.positions.col(column);
    if (wanted >= 1) out->jacobians[a] = group.jacobians[column];
    if (wanted == 2) out->hessians[a] = group.hessians[column];
  }
  return true;
}

bool FrameCache::Potential(const Eigen::VectorXd& p, double* potential,
                           Eigen::VectorXd* gradient, Eigen::MatrixXd* hessian) const {
  const FrameEvaluation* frame = Find(p);
  const int wanted = hessian != nullptr ? 2 : (gradient != nullptr ? 1 : 0);
  if (frame == nullptr || !frame->potential_order || Order(*frame->potential_order) < wanted) {
    ++misses_;
    return false;
  }
  ++hits_;
  *potential = frame->potential;
  if (gradient != nullptr) *gradient = frame->potential_gradient;
  if (hessian != nullptr) *hessian = frame->potential_hessian;
  return true;
}

}  // namespace deformplan
