#include "solvers/contact_clusters_json.h"

namespace deformplan {

nlohmann::ordered_json ContactClustersJson(const ContactClusterMetrics& metrics) {
  nlohmann::ordered_json json;
  json["cycles"] = metrics.cycles;
  json["clusters"] = nlohmann::ordered_json::array();
  for (const ContactCluster& cluster : metrics.clusters)
    json["clusters"].push_back({{"vertices", cluster.candidates.size()},
                                {"rest_centroid", {cluster.rest_centroid.x(), cluster.rest_centroid.y(),
                                                   cluster.rest_centroid.z()}},
                                {"loaded_fraction", cluster.loaded_fraction},
                                {"steps", cluster.steps}});
  return json;
}

}  // namespace deformplan
