#include "solvers/contact_clusters.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "solvers/plan_metrics.h"

namespace deformplan {
namespace {

// Per frame i = 0..T−1, whether each candidate carries a loaded contact.
std::vector<std::vector<bool>> LoadedCandidates(const PlanProblem& plan, const PlanState& state) {
  const double loaded = LoadedForceThreshold(plan);
  std::vector<std::vector<bool>> frames(state.forces.size(),
                                        std::vector<bool>(plan.contact_candidates.size(), false));
  for (size_t i = 0; i < state.forces.size(); ++i)
    for (int c : state.contacts[i])
      if (state.forces[i].col(c).norm() > loaded) frames[i][c] = true;
  return frames;
}

// The representative of k in the union-find forest `parent` (path halving on the way).
int Root(std::vector<int>* parent, int k) {
  std::vector<int>& up = *parent;
  while (up[k] != k) k = up[k] = up[up[k]];
  return k;
}

// Single-linkage groups of `members` (candidate indices, ascending) at the initial pose (u = 0:
// the rest shape, placed rigidly), as positions into `members`, each ascending, ordered by
// their first position. `rest` gets the members' positions there (3 × members).
std::vector<std::vector<int>> LinkClusters(const PlanProblem& plan, const std::vector<int>& members,
                                           Eigen::Matrix3Xd* rest) {
  std::vector<int> vertices;
  for (int c : members) vertices.push_back(plan.contact_candidates[c]);
  VertexEvaluation eval;
  plan.model->EvaluateVertices(plan.initial, vertices, Derivatives::kNone, &eval);
  *rest = eval.positions;
  const double link = kClusterLinkShare * plan.body_size;
  std::vector<int> parent(members.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t a = 0; a < members.size(); ++a)
    for (size_t b = a + 1; b < members.size(); ++b)
      if ((rest->col(a) - rest->col(b)).norm() < link)
        parent[Root(&parent, static_cast<int>(b))] = Root(&parent, static_cast<int>(a));
  // Roots keyed by first appearance, so clusters come out ordered by their smallest member.
  std::map<int, int> cluster_of_root;
  std::vector<std::vector<int>> clusters;
  for (size_t k = 0; k < members.size(); ++k) {
    const int root = Root(&parent, static_cast<int>(k));
    auto [it, inserted] = cluster_of_root.emplace(root, static_cast<int>(clusters.size()));
    if (inserted) clusters.emplace_back();
    clusters[it->second].push_back(static_cast<int>(k));  // Position in `members`.
  }
  return clusters;
}

}  // namespace

ContactClusterMetrics ComputeContactClusters(const PlanProblem& plan, const PlanState& state) {
  ContactClusterMetrics metrics;
  if (state.forces.empty()) return metrics;
  const std::vector<std::vector<bool>> loaded = LoadedCandidates(plan, state);
  std::vector<int> members;
  for (size_t c = 0; c < plan.contact_candidates.size(); ++c)
    if (std::any_of(loaded.begin(), loaded.end(), [c](const std::vector<bool>& f) { return f[c]; }))
      members.push_back(static_cast<int>(c));
  if (members.empty()) return metrics;

  Eigen::Matrix3Xd rest;
  const std::vector<std::vector<int>> groups = LinkClusters(plan, members, &rest);
  const int num_frames = static_cast<int>(loaded.size());
  // cluster_loaded[k][i]: some member of cluster k is loaded in frame i.
  std::vector<std::vector<bool>> cluster_loaded(groups.size(), std::vector<bool>(num_frames));
  for (size_t k = 0; k < groups.size(); ++k) {
    ContactCluster cluster;
    cluster.rest_centroid.setZero();
    for (int position : groups[k]) {
      cluster.candidates.push_back(members[position]);
      cluster.rest_centroid += rest.col(position) / static_cast<double>(groups[k].size());
    }
    int loaded_frames = 0;
    bool ever_loaded = false, lifted = false;  // lifted: unloaded since a loaded frame.
    for (int i = 0; i < num_frames; ++i) {
      const bool now = std::any_of(cluster.candidates.begin(), cluster.candidates.end(),
                                   [&](int c) { return loaded[i][c]; });
      cluster_loaded[k][i] = now;
      loaded_frames += now;
      if (now) {
        cluster.steps += lifted;
        lifted = false;
        ever_loaded = true;
      } else {
        lifted = ever_loaded;
      }
    }
    cluster.loaded_fraction = static_cast<double>(loaded_frames) / num_frames;
    metrics.clusters.push_back(std::move(cluster));
  }

  bool alternates = false;
  for (int i = 0; i < num_frames; ++i) {
    int count = 0;
    for (const std::vector<bool>& flags : cluster_loaded) count += flags[i];
    alternates = alternates || (count > 0 && count < static_cast<int>(groups.size()));
  }
  const bool all_step = std::all_of(metrics.clusters.begin(), metrics.clusters.end(),
                                    [](const ContactCluster& c) { return c.steps > 0; });
  metrics.cycles = metrics.clusters.size() >= 2 && all_step && alternates;
  return metrics;
}

}  // namespace deformplan
