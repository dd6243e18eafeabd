#include "core/mesh/surface_embedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <tbb/parallel_for.h>
#include <Eigen/Dense>

#include "core/mesh/surface_mesh_validation.h"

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

// Barycentric weights of the point of triangle (a, b, c) closest to p, by the Voronoi region
// of p: a corner, an edge or the interior (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d ClosestInTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const double d1 = ab.dot(p - a), d2 = ac.dot(p - a);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const double d3 = ab.dot(p - b), d4 = ac.dot(p - b);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double d5 = ab.dot(p - c), d6 = ac.dot(p - c);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {1 - v, v, 0};
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double v = vb / (va + vb + vc), w = vc / (va + vb + vc);
  return {1 - v - w, v, w};
}

// Tet weights of the point of tet x (corners as columns) closest to p, which lies outside it:
// the closest point is on one of the four faces.
Eigen::Vector4d ClosestInTet(const Eigen::Vector3d& p, const Eigen::Matrix<double, 3, 4>& x,
                             double* distance) {
  Eigen::Vector4d best;
  *distance = std::numeric_limits<double>::infinity();
  for (int skip = 0; skip < 4; ++skip) {
    int corner[3], n = 0;
    for (int k = 0; k < 4; ++k)
      if (k != skip) corner[n++] = k;
    const Eigen::Vector3d w =
        ClosestInTriangle(p, x.col(corner[0]), x.col(corner[1]), x.col(corner[2]));
    const Eigen::Vector3d q =
        w[0] * x.col(corner[0]) + w[1] * x.col(corner[1]) + w[2] * x.col(corner[2]);
    if ((q - p).norm() < *distance) {
      *distance = (q - p).norm();
      best.setZero();
      for (int k = 0; k < 3; ++k) best[corner[k]] = w[k];
    }
  }
  return best;
}

// One vertex's binding while searching.
struct Candidate {
  int tet = -1;
  Eigen::Vector4d weights = Eigen::Vector4d::Zero();
  double min_weight = -std::numeric_limits<double>::infinity();  // Of the vertex itself.
  double distance = std::numeric_limits<double>::infinity();     // To the bound point.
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
    const Eigen::Vector4d w(1.0 - w123.sum(), w123.x(), w123.y(), w123.z());
    const double min_weight = w.minCoeff();
    if (min_weight >= -options.tolerance) {
      if (min_weight > best->min_weight) *best = {t, w, min_weight, 0.0};
      return;
    }
    if (best->min_weight >= -options.tolerance) return;  // Already inside another tet.
    Eigen::Matrix<double, 3, 4> corners;
    for (int k = 0; k < 4; ++k) corners.col(k) = mesh.rest.col(mesh.tets(k, t));
    double distance;
    const Eigen::Vector4d closest = ClosestInTet(x, corners, &distance);
    if (distance < best->distance) *best = {t, closest, min_weight, distance};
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
