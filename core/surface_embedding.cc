#include "core/surface_embedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>
#include <tbb/parallel_for.h>

#include "core/surface_mesh_validation.h"

namespace deformplan {
namespace {

// Tets bucketed by the grid cells their bounding boxes overlap (compressed rows).
class TetGrid {
 public:
  explicit TetGrid(const TetMesh& mesh) {
    lo_ = mesh.rest.rowwise().minCoeff();
    const Eigen::Vector3d extent = mesh.rest.rowwise().maxCoeff() - lo_;
    // About one tet per cell on average: h³ ≈ box volume / E, at least 1e-12 of the extent.
    const double box = std::max(extent.prod(), std::pow(extent.maxCoeff(), 3) * 1e-9);
    h_ = std::max(std::cbrt(box / mesh.num_tets()), 1e-12 * extent.maxCoeff());
    if (!(h_ > 0)) h_ = 1.0;  // All vertices coincide: one cell.
    n_ = ((extent / h_).array().floor() + 1).cast<int>().min(1024).matrix();
    start_.assign(n_.prod() + 1, 0);
    ForEachTetCell(mesh, [&](int, int cell) { ++start_[cell + 1]; });
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    tets_.resize(start_.back());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    ForEachTetCell(mesh, [&](int t, int cell) { tets_[fill[cell]++] = t; });
  }

  double h() const { return h_; }
  const Eigen::Vector3i& n() const { return n_; }
  Eigen::Vector3i CellOf(const Eigen::Vector3d& x) const {
    return ((x - lo_) / h_).array().floor().cast<int>().max(0).min(n_.array() - 1).matrix();
  }
  // Calls visit(t) for every tet listed in cell c (c inside the grid).
  template <typename Visit>
  void ForEachTet(const Eigen::Vector3i& c, Visit visit) const {
    const int cell = c.x() + n_.x() * (c.y() + n_.y() * c.z());
    for (int k = start_[cell]; k < start_[cell + 1]; ++k) visit(tets_[k]);
  }

 private:
  template <typename Visit>
  void ForEachTetCell(const TetMesh& mesh, Visit visit) const {
    for (int t = 0; t < mesh.num_tets(); ++t) {
      Eigen::Matrix<double, 3, 4> x;
      for (int k = 0; k < 4; ++k) x.col(k) = mesh.rest.col(mesh.tets(k, t));
      const Eigen::Vector3i a = CellOf(x.rowwise().minCoeff());
      const Eigen::Vector3i b = CellOf(x.rowwise().maxCoeff());
      for (int k = a.z(); k <= b.z(); ++k)
        for (int j = a.y(); j <= b.y(); ++j)
          for (int i = a.x(); i <= b.x(); ++i) visit(t, i + n_.x() * (j + n_.y() * k));
    }
  }

  Eigen::Vector3d lo_;
  double h_;
  Eigen::Vector3i n_;
  std::vector<int> start_;  // Cell c lists tets_[start_[c], start_[c + 1]).
  std::vector<int> tets_;
};

// One vertex's binding while searching.
struct Candidate {
  int tet = -1;
  Eigen::Vector4d weights = Eigen::Vector4d::Zero();
  double min_weight = -std::numeric_limits<double>::infinity();  // Before clamping.
  double distance = std::numeric_limits<double>::infinity();     // After clamping.
};

}  // namespace

bool SurfaceEmbeddingOptions::IsValid(std::string* why) const {
  if (!(tolerance >= 0 && tolerance < 0.25)) {
    *why = "SurfaceEmbeddingOptions.tolerance = " + std::to_string(tolerance) +
           " must lie in [0, 0.25)";
    return false;
  }
  return true;
}

StatusOr<SurfaceEmbedding> EmbedSurface(const TetMesh& mesh, const SurfaceMesh& surface,
                                        const SurfaceEmbeddingOptions& options,
                                        SurfaceEmbeddingReport* report) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  if (Status valid = ValidateSurfaceMesh(surface); !valid.ok()) return valid;
  if (mesh.num_tets() == 0) return Status::Error("EmbedSurface: the tet mesh has no tets");

  // Inverse edge matrices: weights 1..3 of x in tet t are inverse[t] (x − x0).
  std::vector<Eigen::Matrix3d> inverse(mesh.num_tets());
  for (int t = 0; t < mesh.num_tets(); ++t) {
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k)
      edges.col(k) = mesh.rest.col(mesh.tets(k + 1, t)) - mesh.rest.col(mesh.tets(0, t));
    const double det = edges.determinant();
    if (!(std::abs(det) > 0)) {
      return Status::Error("EmbedSurface: tet " + std::to_string(t) + " is degenerate");
    }
    inverse[t] = edges.inverse();
  }
  const TetGrid grid(mesh);

  const auto consider = [&](int t, const Eigen::Vector3d& x, Candidate* best) {
    const Eigen::Vector3d w123 = inverse[t] * (x - mesh.rest.col(mesh.tets(0, t)));
    Eigen::Vector4d w(1.0 - w123.sum(), w123.x(), w123.y(), w123.z());
    const double min_weight = w.minCoeff();
    if (min_weight >= -options.tolerance) {
      if (min_weight > best->min_weight) *best = {t, w, min_weight, 0.0};
      return;
    }
    w = w.cwiseMax(0.0);
    w /= w.sum();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) p += w[k] * mesh.rest.col(mesh.tets(k, t));
    const double distance = (p - x).norm();
    if (best->min_weight < -options.tolerance && distance < best->distance)
      *best = {t, w, min_weight, distance};
  };

  SurfaceEmbedding embedding;
  embedding.surface = surface;
  embedding.tet.resize(surface.num_vertices());
  embedding.barycentric.resize(4, surface.num_vertices());
  std::vector<double> distance(surface.num_vertices(), 0.0);
  std::vector<char> outside(surface.num_vertices(), 0);
  const int max_ring = grid.n().maxCoeff();
  tbb::parallel_for(0, surface.num_vertices(), [&](int v) {
    const Eigen::Vector3d x = surface.vertices.col(v);
    const Eigen::Vector3i center = grid.CellOf(x);
    Candidate best;
    // Ring r holds the cells at Chebyshev distance r from the vertex's (clamped) cell; cells
    // beyond it are at least r·h away, so the search stops once the best is that close.
    for (int r = 0; r <= max_ring; ++r) {
      const Eigen::Vector3i lo = (center.array() - r).max(0).matrix();
      const Eigen::Vector3i hi = (center.array() + r).min(grid.n().array() - 1).matrix();
      for (int k = lo.z(); k <= hi.z(); ++k)
        for (int j = lo.y(); j <= hi.y(); ++j)
          for (int i = lo.x(); i <= hi.x(); ++i) {
            const Eigen::Vector3i c(i, j, k);
            if ((c - center).cwiseAbs().maxCoeff() != r) continue;
            grid.ForEachTet(c, [&](int t) { consider(t, x, &best); });
          }
      if (best.distance <= r * grid.h()) break;
    }
    CHECK_GE(best.tet, 0) << "no tet reached from surface vertex " << v;
    embedding.tet[v] = best.tet;
    embedding.barycentric.col(v) = best.weights;
    distance[v] = best.distance;
    outside[v] = best.min_weight < -options.tolerance;
  });

  if (report != nullptr) {
    *report = SurfaceEmbeddingReport();
    for (int v = 0; v < surface.num_vertices(); ++v) {
      report->num_outside += outside[v];
      report->max_distance = std::max(report->max_distance, distance[v]);
    }
  }
  return embedding;
}

}  // namespace deformplan
