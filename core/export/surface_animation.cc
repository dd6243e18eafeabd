#include "core/export/surface_animation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/mesh/surface_patches.h"

namespace deformplan {
namespace {

std::string Shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

// Without a render surface the body is drawn as its tet mesh's boundary: each boundary vertex
// bound to one tet holding it with weight 1 on that corner.
StatusOr<SurfaceEmbedding> BoundaryEmbedding(const TetMesh& mesh) {
  StatusOr<SurfacePatches> patches = ExtractSurfacePatches(mesh);
  if (!patches.ok()) return patches.status();
  const Eigen::Matrix3Xi& faces = patches.value().triangles;
  std::vector<int> surface_index(mesh.num_vertices(), -1);
  std::vector<int> used;
  for (Eigen::Index f = 0; f < faces.cols(); ++f)
    for (int k = 0; k < 3; ++k)
      if (surface_index[faces(k, f)] < 0) {
        surface_index[faces(k, f)] = static_cast<int>(used.size());
        used.push_back(faces(k, f));
      }
  // A tet and corner slot holding each tet-mesh vertex.
  std::vector<std::pair<int, int>> holder(mesh.num_vertices(), {-1, -1});
  for (int t = 0; t < mesh.num_tets(); ++t)
    for (int c = 0; c < 4; ++c) holder[mesh.tets(c, t)] = {t, c};
  SurfaceEmbedding embedding;
  const int n = static_cast<int>(used.size());
  embedding.surface.vertices.resize(3, n);
  embedding.surface.triangles.resize(3, faces.cols());
  embedding.tet.resize(n);
  embedding.barycentric = Eigen::Matrix4Xd::Zero(4, n);
  for (int k = 0; k < n; ++k) {
    embedding.surface.vertices.col(k) = mesh.rest.col(used[k]);
    embedding.tet[k] = holder[used[k]].first;
    embedding.barycentric(holder[used[k]].second, k) = 1.0;
  }
  for (Eigen::Index f = 0; f < faces.cols(); ++f)
    for (int k = 0; k < 3; ++k) embedding.surface.triangles(k, f) = surface_index[faces(k, f)];
  return embedding;
}

// Area-weighted vertex normals: the sum of the incident faces' (unnormalized) cross products,
// normalized; a vertex on no face (or only on degenerate ones) gets +z.
Eigen::Matrix3Xd VertexNormals(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xi& triangles) {
  Eigen::Matrix3Xd normals = Eigen::Matrix3Xd::Zero(3, x.cols());
  for (Eigen::Index f = 0; f < triangles.cols(); ++f) {
    const Eigen::Vector3d a = x.col(triangles(0, f)), b = x.col(triangles(1, f)),
                          c = x.col(triangles(2, f));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) normals.col(triangles(k, f)) += n;
  }
  for (Eigen::Index v = 0; v < normals.cols(); ++v) {
    const double length = normals.col(v).norm();
    if (length > 0) {
      normals.col(v) /= length;
    } else {
      normals.col(v) = Eigen::Vector3d::UnitZ();
    }
  }
  return normals;
}

}  // namespace

StatusOr<SurfaceAnimation> AnimateSurface(const Body& body, const ReducedModel& model,
                                          const Eigen::MatrixXd& frames) {
  if (frames.rows() != model.dof() || frames.cols() < 1) {
    return Status::Error("trajectory is " + Shape(frames) + ", expected " +
                         std::to_string(model.dof()) + " x (at least 1 frame)");
  }
  if (body.mesh.num_vertices() != model.num_vertices()) {
    return Status::Error("the body has " + std::to_string(body.mesh.num_vertices()) +
                         " vertices but the model " + std::to_string(model.num_vertices()));
  }
  SurfaceEmbedding boundary;
  if (!body.embedding) {
    StatusOr<SurfaceEmbedding> made = BoundaryEmbedding(body.mesh);
    if (!made.ok()) return made.status();
    boundary = std::move(made).value();
  }
  const SurfaceEmbedding& embedding = body.embedding ? *body.embedding : boundary;

  // Evaluate only the tet corners the surface uses; slot[j] is vertex j's column in them.
  std::vector<int> corners;
  std::vector<int> slot(model.num_vertices(), -1);
  const int num_surface = embedding.surface.num_vertices();
  for (int k = 0; k < num_surface; ++k)
    for (int c = 0; c < 4; ++c) {
      const int j = body.mesh.tets(c, embedding.tet[k]);
      if (slot[j] < 0) {
        slot[j] = static_cast<int>(corners.size());
        corners.push_back(j);
      }
    }

  SurfaceAnimation animation;
  animation.triangles = embedding.surface.triangles;
  animation.rest = embedding.surface.vertices;
  VertexEvaluation evaluation;
  for (Eigen::Index i = 0; i < frames.cols(); ++i) {
    model.EvaluateVertices(frames.col(i), corners, Derivatives::kNone, &evaluation);
    Eigen::Matrix3Xd x(3, num_surface);
    for (int k = 0; k < num_surface; ++k) {
      x.col(k).setZero();
      for (int c = 0; c < 4; ++c)
        x.col(k) += embedding.barycentric(c, k) *
                    evaluation.positions.col(slot[body.mesh.tets(c, embedding.tet[k])]);
    }
    animation.normals.push_back(VertexNormals(x, animation.triangles));
    animation.positions.push_back(std::move(x));
  }
  return animation;
}

SceneGeometry MakeSceneGeometry(const Environment* environment, const SurfaceAnimation& animation) {
  SceneGeometry geometry;
  if (environment == nullptr) return geometry;
  for (int k = 0; k < environment->num_meshes(); ++k)
    geometry.obstacles.push_back(environment->world_mesh(k));
  if (!environment->ground() || animation.num_frames() == 0) return geometry;

  Eigen::Vector3d low = animation.positions[0].rowwise().minCoeff();
  Eigen::Vector3d high = animation.positions[0].rowwise().maxCoeff();
  for (const Eigen::Matrix3Xd& x : animation.positions) {
    low = low.cwiseMin(x.rowwise().minCoeff());
    high = high.cwiseMax(x.rowwise().maxCoeff());
  }
  const Eigen::Vector3d rest_extent =
      animation.rest.rowwise().maxCoeff() - animation.rest.rowwise().minCoeff();
  const double half_side = 0.5 * (high - low).maxCoeff() + rest_extent.maxCoeff();

  // The plane nᵀx = height with an orthonormal basis (e1, e2) in it, e1 × e2 = n.
  const GroundPlane& plane = *environment->ground();
  const Eigen::Vector3d n = plane.normal.normalized();
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = n.cross(helper).cross(n).normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  const Eigen::Vector3d middle = 0.5 * (low + high);
  const Eigen::Vector3d centre = middle - (n.dot(middle) - plane.height) * n;

  SurfaceMesh ground;
  ground.vertices.resize(3, 4);
  ground.vertices.col(0) = centre - half_side * e1 - half_side * e2;
  ground.vertices.col(1) = centre + half_side * e1 - half_side * e2;
  ground.vertices.col(2) = centre + half_side * e1 + half_side * e2;
  ground.vertices.col(3) = centre - half_side * e1 + half_side * e2;
  ground.triangles.resize(3, 2);
  ground.triangles << 0, 0, 1, 2, 2, 3;
  geometry.ground = std::move(ground);
  return geometry;
}

}  // namespace deformplan
