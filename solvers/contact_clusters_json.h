// The contact clusters as summary.json reports them (deformplan_optimize's "contact_clusters").
#ifndef DEFORMPLAN_SOLVERS_CONTACT_CLUSTERS_JSON_H_
#define DEFORMPLAN_SOLVERS_CONTACT_CLUSTERS_JSON_H_

#include <nlohmann/json.hpp>

#include "solvers/contact_clusters.h"

namespace deformplan {

// {cycles, clusters: [{vertices (tet-mesh vertex count), rest_centroid [x, y, z] (m, at the
// initial pose), loaded_fraction, steps}, ...]}.
nlohmann::ordered_json ContactClustersJson(const ContactClusterMetrics& metrics);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_CONTACT_CLUSTERS_JSON_H_
