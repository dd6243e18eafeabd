#include "core/world/self_contact_set.h"

#include <algorithm>

#include <glog/logging.h>
#include <tbb/parallel_for.h>

#include "core/world/deforming_surface.h"

namespace deformplan {
namespace {

std::vector<int> SortedCorners(const Eigen::Matrix3Xi& triangles) {
  std::vector<int> vertices(triangles.data(), triangles.data() + triangles.size());
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

// The boundary surface renumbered onto its own vertices (0..|surface_vertices| − 1), at rest.
SurfaceMesh CompactSurface(const ReducedModel& model, const Eigen::Matrix3Xi& triangles,
                           const std::vector<int>& surface_vertices) {
  CHECK_GT(triangles.cols(), 0) << "no surface triangles";
  CHECK(triangles.minCoeff() >= 0 && triangles.maxCoeff() < model.num_vertices())
      << "triangle corner outside the model's " << model.num_vertices() << " vertices";
  SurfaceMesh mesh;
  mesh.triangles.resize(3, triangles.cols());
  for (int t = 0; t < triangles.cols(); ++t)
    for (int k = 0; k < 3; ++k)
      mesh.triangles(k, t) = static_cast<int>(
          std::lower_bound(surface_vertices.begin(), surface_vertices.end(), triangles(k, t)) -
          surface_vertices.begin());
  VertexEvaluation eval;
  model.EvaluateVertices(Eigen::VectorXd::Zero(model.dof()), surface_vertices, Derivatives::kNone,
                         &eval);
  mesh.vertices = eval.positions;
  return mesh;
}

DeformingSurfaceOptions SurfaceOptions(const SelfContactSetOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  DeformingSurfaceOptions surface;
  surface.neighbourhood_rings = options.neighbourhood_rings;
  return surface;
}

}  // namespace

bool SelfContactSetOptions::IsValid(std::string* why) const {
  if (!(search_radius > 0)) {
    *why = "SelfContactSetOptions.search_radius must be > 0, got " + std::to_string(search_radius);
    return false;
  }
  if (neighbourhood_rings < 1) {
    *why = "SelfContactSetOptions.neighbourhood_rings must be >= 1, got " +
           std::to_string(neighbourhood_rings);
    return false;
  }
  return true;
}

SelfContactSet::SelfContactSet(const ReducedModel& model, const Eigen::Matrix3Xi& triangles,
                               int num_frames, const SelfContactSetOptions& options)
    : model_(model),
      options_(options),
      surface_vertices_(SortedCorners(triangles)),
      // DeformingSurface CHECK-fails on num_frames < 1 before pairs_ is sized.
      surface_(std::make_unique<DeformingSurface>(
          CompactSurface(model, triangles, surface_vertices_), num_frames,
          SurfaceOptions(options))),
      pairs_(num_frames + 1) {}

SelfContactSet::~SelfContactSet() = default;

int SelfContactSet::Update(const Eigen::MatrixXd& frames) {
  const int num_frames = surface_->num_frames();
  CHECK_EQ(frames.rows(), model_.dof());
  CHECK_EQ(frames.cols(), num_frames + 1);
  const Eigen::Matrix3Xi& local = surface_->triangles();
  tbb::parallel_for(1, num_frames + 1, [&](int i) {
    VertexEvaluation eval;
    model_.EvaluateVertices(frames.col(i), surface_vertices_, Derivatives::kNone, &eval);
    surface_->Update(i - 1, eval.positions);
    std::vector<SelfContactPair>& pairs = pairs_[i];
    pairs.clear();
    for (const SelfContactCandidate& c :
         surface_->FindSelfContactCandidates(i - 1, options_.search_radius)) {
      SelfContactPair pair;
      pair.vertex = surface_vertices_[c.vertex];
      for (int k = 0; k < 3; ++k)
        pair.corners[k] = surface_vertices_[local(k, c.closest.triangle)];
      pair.barycentric = c.closest.barycentric;
      pair.distance = c.closest.distance;
      pairs.push_back(pair);
    }
  });
  int total = 0;
  for (const auto& frame_pairs : pairs_) total += static_cast<int>(frame_pairs.size());
  return total;
}

const std::vector<SelfContactPair>& SelfContactSet::pairs(int frame) const {
  CHECK(frame >= 1 && frame < static_cast<int>(pairs_.size())) << "frame " << frame;
  return pairs_[frame];
}

}  // namespace deformplan
