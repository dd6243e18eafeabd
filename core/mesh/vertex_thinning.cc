#include "core/mesh/vertex_thinning.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <glog/logging.h>

namespace deformplan {

std::vector<int> ThinVertices(const Eigen::Matrix3Xd& positions, const std::vector<int>& vertices,
                              double spacing) {
  CHECK(spacing >= 0 && std::isfinite(spacing)) << "spacing = " << spacing;
  for (int v : vertices) CHECK(v >= 0 && v < positions.cols()) << "vertex " << v;
  std::vector<int> kept;
  if (spacing == 0 || vertices.empty()) {
    kept = vertices;
    std::sort(kept.begin(), kept.end());
    return kept;
  }
  Eigen::Vector3d lo = positions.col(vertices.front());
  for (int v : vertices) lo = lo.cwiseMin(positions.col(v));
  // Cube key → (squared distance to the cube's centre, vertex), the best so far. An ordered
  // map, so the result does not depend on hashing.
  std::map<std::tuple<long, long, long>, std::pair<double, int>> best;
  for (int v : vertices) {
    const Eigen::Vector3d cell = (positions.col(v) - lo) / spacing;
    const Eigen::Vector3d floor = cell.array().floor();
    const std::tuple<long, long, long> key{static_cast<long>(floor.x()),
                                           static_cast<long>(floor.y()),
                                           static_cast<long>(floor.z())};
    const double distance = (cell - floor - Eigen::Vector3d::Constant(0.5)).squaredNorm();
    const auto [it, inserted] = best.try_emplace(key, distance, v);
    if (!inserted && std::make_pair(distance, v) < it->second) it->second = {distance, v};
  }
  kept.reserve(best.size());
  for (const auto& entry : best) kept.push_back(entry.second.second);
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace deformplan
