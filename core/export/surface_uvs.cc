#include "core/export/surface_uvs.h"

#include <glog/logging.h>

#include <map>
#include <string>
#include <tuple>

namespace deformplan {
namespace {

// Positions moved to the bounding box's low corner and divided by its longest side.
Eigen::Matrix3Xd Normalized(const Eigen::Matrix3Xd& x) {
  const Eigen::Vector3d low = x.rowwise().minCoeff();
  const double longest = (x.rowwise().maxCoeff() - low).maxCoeff();
  return (x.colwise() - low) / (longest > 0 ? longest : 1.0);
}

// Both welds start from the same file with the same tolerance, so their vertices agree to
// rounding; this allows for the body's scaling to body.size.
constexpr double kMatchTolerance = 1e-9;

}  // namespace

Status AttachCornerUvs(const ImportedMesh& source, SurfaceAnimation* animation) {
  CHECK(animation != nullptr);
  if (source.corner_uvs.cols() == 0) return Status::Error("the mesh file has no UVs");
  const SurfaceMesh& mesh = source.mesh;
  if (mesh.num_vertices() != animation->num_vertices() ||
      mesh.triangles.cols() != animation->triangles.cols())
    return Status::Error("the mesh file has " + std::to_string(mesh.num_vertices()) +
                         " vertices and " + std::to_string(mesh.num_triangles()) +
                         " triangles, the body's render surface " +
                         std::to_string(animation->num_vertices()) + " and " +
                         std::to_string(animation->triangles.cols()));
  if (mesh.triangles != animation->triangles)
    return Status::Error("the mesh file's triangles differ from the body's render surface");
  const double gap = (Normalized(mesh.vertices) - Normalized(animation->rest)).cwiseAbs().maxCoeff();
  if (!(gap <= kMatchTolerance))
    return Status::Error("the mesh file's vertices differ from the body's render surface by " +
                         std::to_string(gap) + " of its size");
  CHECK_EQ(source.corner_uvs.cols(), 3 * mesh.triangles.cols());
  animation->corner_uvs = source.corner_uvs;
  return Status::Ok();
}

UvSeamSplit SplitAtUvSeams(const Eigen::Matrix3Xi& triangles, const Eigen::Matrix2Xd& corner_uvs) {
  CHECK_EQ(corner_uvs.cols(), 3 * triangles.cols());
  UvSeamSplit split;
  split.triangles.resize(3, triangles.cols());
  std::map<std::tuple<int, double, double>, int> index;
  std::vector<Eigen::Vector2d> uvs;
  for (Eigen::Index f = 0; f < triangles.cols(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d uv = corner_uvs.col(3 * f + k);
      const auto key = std::make_tuple(triangles(k, f), uv.x(), uv.y());
      auto [it, added] = index.emplace(key, static_cast<int>(uvs.size()));
      if (added) {
        split.surface_vertex.push_back(triangles(k, f));
        uvs.push_back(uv);
      }
      split.triangles(k, f) = it->second;
    }
  split.uvs.resize(2, static_cast<Eigen::Index>(uvs.size()));
  for (size_t u = 0; u < uvs.size(); ++u) split.uvs.col(static_cast<Eigen::Index>(u)) = uvs[u];
  return split;
}

}  // namespace deformplan
