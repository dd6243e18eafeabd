#include "core/mesh/tet_mesh_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <glog/logging.h>
#include <Eigen/Dense>

namespace deformplan {
namespace {

int Find(std::vector<int>* parent, int x) {
  while ((*parent)[x] != x) x = (*parent)[x] = (*parent)[(*parent)[x]];
  return x;
}

// Face-connected pieces, by union-find over tets sharing a sorted corner triple.
int CountFaceComponents(const TetMesh& mesh) {
  std::vector<std::array<int, 4>> faces;  // Sorted corners of a face, then its tet.
  faces.reserve(4 * mesh.num_tets());
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 4> f;
      int n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != skip) f[n++] = mesh.tets(k, t);
      std::sort(f.begin(), f.begin() + 3);
      f[3] = t;
      faces.push_back(f);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<int> parent(mesh.num_tets());
  std::iota(parent.begin(), parent.end(), 0);
  int components = mesh.num_tets();
  for (size_t i = 1; i < faces.size(); ++i) {
    if (!std::equal(faces[i].begin(), faces[i].begin() + 3, faces[i - 1].begin())) continue;
    const int a = Find(&parent, faces[i][3]), b = Find(&parent, faces[i - 1][3]);
    if (a != b) {
      parent[a] = b;
      --components;
    }
  }
  return components;
}

}  // namespace

TetMeshStats ComputeTetMeshStats(const TetMesh& mesh) {
  CHECK_GT(mesh.num_tets(), 0);
  TetMeshStats stats;
  stats.min_volume = stats.min_quality = std::numeric_limits<double>::infinity();
  stats.max_volume = stats.max_quality = -std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.num_tets(); ++t) {
    Eigen::Matrix<double, 3, 4> x;
    for (int k = 0; k < 4; ++k) x.col(k) = mesh.rest.col(mesh.tets(k, t));
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k) edges.col(k) = x.col(k + 1) - x.col(0);
    const double volume = edges.determinant() / 6.0;
    double squared_edges = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) squared_edges += (x.col(a) - x.col(b)).squaredNorm();
    const double l_rms = std::sqrt(squared_edges / 6.0);
    const double quality = 6.0 * std::sqrt(2.0) * volume / (l_rms * l_rms * l_rms);
    stats.total_volume += volume;
    stats.min_volume = std::min(stats.min_volume, volume);
    stats.max_volume = std::max(stats.max_volume, volume);
    stats.min_quality = std::min(stats.min_quality, quality);
    stats.max_quality = std::max(stats.max_quality, quality);
  }
  stats.num_components = CountFaceComponents(mesh);
  return stats;
}

}  // namespace deformplan
