#include "core/export/surface_animation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/math/rotation.h"
#include "core/mesh/box_tet_mesh.h"
#include "core/mesh/surface_embedding.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

using testing_util::MakeSmallLinearModel;
using testing_util::RigidPose;

// The small linear model's body (the same 2 × 1 × 1-cell box) with a render surface: a
// tetrahedron with one corner on a tet-mesh vertex, one on the midpoint of a box edge and two
// inside the box.
Body TinyBody(const TetMesh& mesh) {
  Body body;
  body.mesh = mesh;
  SurfaceMesh surface;
  surface.vertices.resize(3, 4);
  surface.vertices.col(0) = mesh.rest.col(0);
  surface.vertices.col(1) = 0.5 * (mesh.rest.col(0) + mesh.rest.col(1));
  surface.vertices.col(2) = Eigen::Vector3d(0.13, 0.11, 0.07);
  surface.vertices.col(3) = Eigen::Vector3d(0.31, 0.05, 0.16);
  surface.triangles.resize(3, 4);
  surface.triangles << 0, 0, 0, 1, 2, 3, 1, 3, 1, 2, 3, 2;
  StatusOr<SurfaceEmbedding> embedding = EmbedSurface(mesh, surface);
  CHECK(embedding.ok()) << embedding.status().message();
  body.embedding = std::move(embedding).value();
  return body;
}

Eigen::MatrixXd RandomFrames(int dof, int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  return Eigen::MatrixXd::NullaryExpr(dof, count, [&] { return 0.5 * unit(rng); });
}

TEST(AnimateSurface, VerticesOnTheTetMeshFollowTheModel) {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2});
  const auto model = MakeSmallLinearModel();
  const Body body = TinyBody(mesh);
  const Eigen::MatrixXd frames = RandomFrames(model->dof(), 3);
  StatusOr<SurfaceAnimation> animation = AnimateSurface(body, *model, frames);
  ASSERT_TRUE(animation.ok()) << animation.status().message();
  ASSERT_EQ(animation.value().num_frames(), 3);
  EXPECT_EQ(animation.value().triangles, body.embedding->surface.triangles);
  for (int i = 0; i < 3; ++i) {
    VertexEvaluation model_vertices;
    model->EvaluateVertices(frames.col(i), {0, 1}, Derivatives::kNone, &model_vertices);
    const Eigen::Matrix3Xd& x = animation.value().positions[i];
    ASSERT_EQ(x.cols(), 4);
    EXPECT_LT((x.col(0) - model_vertices.positions.col(0)).norm(), 1e-12) << i;
    // The model is affine inside each tet, so an edge midpoint is the corners' mean.
    EXPECT_LT((x.col(1) - 0.5 * (model_vertices.positions.col(0) + model_vertices.positions.col(1)))
                  .norm(),
              1e-12)
        << i;
  }
}

TEST(AnimateSurface, RigidPoseMovesInteriorPointsAndNormalsRigidly) {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2});
  const auto model = MakeSmallLinearModel();
  const Body body = TinyBody(mesh);
  const Eigen::Vector3d c(0.3, -0.2, 1.1), w(0.4, -0.7, 0.2);
  Eigen::MatrixXd frames(model->dof(), 2);
  frames.col(0) = RigidPose(*model, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  frames.col(1) = RigidPose(*model, c, w);
  StatusOr<SurfaceAnimation> animation = AnimateSurface(body, *model, frames);
  ASSERT_TRUE(animation.ok()) << animation.status().message();
  const Eigen::VectorXd& m = model->vertex_masses();
  const Eigen::Vector3d com = mesh.rest * m / m.sum();
  const Eigen::Matrix3d rotation = RotationFromVector(w);
  const SurfaceAnimation& a = animation.value();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d x = body.embedding->surface.vertices.col(k);
    EXPECT_LT((a.positions[0].col(k) - (x - com)).norm(), 1e-12) << k;
    EXPECT_LT((a.positions[1].col(k) - (rotation * (x - com) + c)).norm(), 1e-12) << k;
    EXPECT_NEAR(a.normals[0].col(k).norm(), 1.0, 1e-12) << k;
    EXPECT_LT((a.normals[1].col(k) - rotation * a.normals[0].col(k)).norm(), 1e-12) << k;
  }
  // Corner 0's normal is the mean direction of its three faces' outward normals.
  const Eigen::Matrix3Xd& x = a.positions[0];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int f = 0; f < 3; ++f) {
    const Eigen::Vector3i t = a.triangles.col(f);
    sum += (x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0]));
  }
  EXPECT_LT((a.normals[0].col(0) - sum.normalized()).norm(), 1e-12);
}

TEST(AnimateSurface, WithoutEmbeddingDrawsTheTetBoundary) {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2});
  const auto model = MakeSmallLinearModel();
  Body body;
  body.mesh = mesh;
  const Eigen::MatrixXd frames = RandomFrames(model->dof(), 2);
  StatusOr<SurfaceAnimation> animation = AnimateSurface(body, *model, frames);
  ASSERT_TRUE(animation.ok()) << animation.status().message();
  const SurfaceAnimation& a = animation.value();
  // A 2 × 1 × 1 box of cubes: 12 vertices (all on the boundary), 2 triangles per cube face.
  EXPECT_EQ(a.num_vertices(), 12);
  EXPECT_EQ(a.triangles.cols(), 2 * (2 * 2 + 2 * 2 + 2 * 1));
  VertexEvaluation all;
  model->EvaluateVertices(frames.col(1), testing_util::AllVertices(*model), Derivatives::kNone,
                          &all);
  for (int k = 0; k < a.num_vertices(); ++k) {
    // Surface vertex k sits on some tet-mesh vertex: find it by rest position.
    int j = 0;
    while ((mesh.rest.col(j) - a.rest.col(k)).norm() > 0) ++j;
    EXPECT_LT((a.positions[1].col(k) - all.positions.col(j)).norm(), 1e-12) << k;
  }
}

TEST(AnimateSurface, RejectsAWrongTrajectoryShape) {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2});
  const auto model = MakeSmallLinearModel();
  const Body body = TinyBody(mesh);
  StatusOr<SurfaceAnimation> animation =
      AnimateSurface(body, *model, Eigen::MatrixXd::Zero(model->dof() + 1, 3));
  ASSERT_FALSE(animation.ok());
  EXPECT_NE(animation.status().message().find("10 x 3"), std::string::npos)
      << animation.status().message();
}

TEST(MakeSceneGeometry, GroundPatchLiesUnderTheWholeMotion) {
  const TetMesh mesh = MakeBoxTetMesh({2, 1, 1}, {0.4, 0.2, 0.2});
  const auto model = MakeSmallLinearModel();
  const Body body = TinyBody(mesh);
  Eigen::MatrixXd frames(model->dof(), 2);
  frames.col(0) = RigidPose(*model, Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d::Zero());
  frames.col(1) = RigidPose(*model, Eigen::Vector3d(2.0, 1.0, 0.5), Eigen::Vector3d::Zero());
  StatusOr<SurfaceAnimation> animation = AnimateSurface(body, *model, frames);
  ASSERT_TRUE(animation.ok());
  GroundPlane plane;
  plane.height = -0.05;
  StaticMesh box{SurfaceMesh(), MeshPose()};
  box.mesh.vertices = Eigen::Matrix3Xd::Random(3, 4);
  box.mesh.triangles.resize(3, 4);
  box.mesh.triangles << 0, 0, 0, 1, 1, 2, 3, 3, 2, 3, 1, 2;
  box.pose.translation = Eigen::Vector3d(5, 0, 0);
  StatusOr<Environment> environment = Environment::Create(plane, {box});
  ASSERT_TRUE(environment.ok()) << environment.status().message();
  const SceneGeometry geometry = MakeSceneGeometry(&environment.value(), animation.value());
  ASSERT_EQ(geometry.obstacles.size(), 1u);
  EXPECT_LT(
      (geometry.obstacles[0].vertices.col(0) - box.mesh.vertices.col(0) - box.pose.translation)
          .norm(),
      1e-12);
  ASSERT_TRUE(geometry.ground.has_value());
  const SurfaceMesh& ground = *geometry.ground;
  EXPECT_EQ(ground.triangles.cols(), 2);
  for (int v = 0; v < 4; ++v) EXPECT_NEAR(ground.vertices(2, v), -0.05, 1e-12);
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3i t = ground.triangles.col(f);
    const Eigen::Vector3d n = (ground.vertices.col(t[1]) - ground.vertices.col(t[0]))
                                  .cross(ground.vertices.col(t[2]) - ground.vertices.col(t[0]));
    EXPECT_GT(n.z(), 0) << "triangle " << f << " faces down";
  }
  const Eigen::Vector3d low = ground.vertices.rowwise().minCoeff();
  const Eigen::Vector3d high = ground.vertices.rowwise().maxCoeff();
  for (const Eigen::Matrix3Xd& x : animation.value().positions)
    for (int k = 0; k < x.cols(); ++k) {
      EXPECT_GT(x(0, k), low.x());
      EXPECT_LT(x(0, k), high.x());
      EXPECT_GT(x(1, k), low.y());
      EXPECT_LT(x(1, k), high.y());
    }
  EXPECT_FALSE(MakeSceneGeometry(nullptr, animation.value()).ground.has_value());
}

}  // namespace
}  // namespace deformplan
