// Which parts of the body carry the load, frame by frame: the figures that tell a gait from a
// shuffle or a hop (issue 12). The contact candidates that carry a loaded contact in some frame
// are grouped into clusters (a spider's leg tips) by a fixed rule, and each cluster reports the
// fraction of frames in which it is loaded and how often it steps.
#ifndef DEFORMPLAN_SOLVERS_CONTACT_CLUSTERS_H_
#define DEFORMPLAN_SOLVERS_CONTACT_CLUSTERS_H_

#include <vector>

#include <Eigen/Core>

#include "solvers/plan_objective.h"

namespace deformplan {

// Two loaded candidates belong to one cluster when a chain of loaded candidates joins them
// with every link shorter than this fraction of the body size L (bounding-box diagonal),
// measured in the rest shape (single linkage; independent of the order of the candidates).
inline constexpr double kClusterLinkShare = 0.1;

struct ContactCluster {
  std::vector<int> candidates;    // Indices into PlanProblem::contact_candidates, ascending.
  Eigen::Vector3d rest_centroid;  // Mean rest position of the members at the initial pose, m.
  // Fraction of the T frames' equations (i = 0..T−1, force acting at p_{i+1}) in which some
  // member carries a loaded contact (PlanMetrics' definition, LoadedForceThreshold).
  double loaded_fraction = 0;
  int steps = 0;  // Touch-downs after a lift-off: loaded in frame i, unloaded before, loaded earlier.
};

struct ContactClusterMetrics {
  // Ordered by the smallest candidate index of each cluster (deterministic).
  std::vector<ContactCluster> clusters;
  // The contact set cycles: at least two clusters, every cluster steps at least once (it is
  // loaded, lifts off and is loaded again), and in some frame some clusters are loaded while
  // others are not (they alternate rather than all lift and land together as in a hop).
  bool cycles = false;
};

// `state.forces` and `state.contacts` as the optimizer returns them (T entries each); empty
// forces (no environment) give no clusters.
ContactClusterMetrics ComputeContactClusters(const PlanProblem& plan, const PlanState& state);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTACT_CLUSTERS_H_
