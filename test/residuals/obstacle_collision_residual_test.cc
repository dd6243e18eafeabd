#include "residuals/obstacle_collision_residual.h"

#include <gtest/gtest.h>

#include "test/testing/cost_function_checker.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

// A closed unit cube obstacle centred at (1, 0, 0.5), triangles facing outward.
Environment CubeObstacle() {
  StaticMesh cube;
  cube.mesh.vertices.resize(3, 8);
  for (int k = 0; k < 8; ++k)
    cube.mesh.vertices.col(k) = Eigen::Vector3d(k & 1, (k >> 1) & 1, (k >> 2) & 1) -
                                Eigen::Vector3d(0.5, 0.5, 0.0);
  cube.mesh.triangles.resize(3, 12);
  cube.mesh.triangles << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 6, 7, 4, 6, 3, 7,                    //
      3, 1, 7, 6, 5, 4, 7, 3, 6, 2, 7, 5;
  cube.pose.translation = Eigen::Vector3d(1.0, 0.0, 0.0);
  auto environment = Environment::Create(std::nullopt, {cube});
  CHECK(environment.ok()) << environment.status().message();
  return std::move(environment).value();
}

TEST(ObstacleCollisionResidual, JacobiansMatchFiniteDifferencesNearAndInside) {
  const auto model = testing_util::MakeSmallLinearModel();
  const Environment cube = CubeObstacle();
  ObstacleCollisionResidual residual(*model, cube, 5, 0.1, 4.0);
  std::mt19937 rng(9);
  for (double x : {0.42, 0.6}) {  // Vertex 5 lies just outside, then inside the cube.
    Eigen::VectorXd p = testing_util::RandomVector(model->dof(), 0.02, &rng);
    p.segment<3>(model->layout().c()) = Eigen::Vector3d(x, 0.05, 0.5);
    testing_util::ExpectJacobiansMatchFiniteDifferences(residual, {p});
  }
}

TEST(ObstacleCollisionResidual, IsZeroBeyondTheMarginAndTheGapWithin) {
  const auto model = testing_util::MakeSmallLinearModel();
  const Environment cube = CubeObstacle();
  const int vertex = 5;
  ObstacleCollisionResidual residual(*model, cube, vertex, 0.1, 4.0);
  for (double x : {-1.0, 0.3}) {
    const Eigen::VectorXd p = testing_util::RigidPose(*model, {x, 0.0, 0.5}, Eigen::Vector3d::Zero());
    VertexEvaluation eval;
    model->EvaluateVertices(p, {vertex}, Derivatives::kNone, &eval);
    const double d = cube.SignedDistance(eval.positions.col(0));
    double r = -1;
    const double* blocks[] = {p.data()};
    ASSERT_TRUE(residual.Evaluate(blocks, &r, nullptr));
    EXPECT_NEAR(r, 2.0 * std::max(0.0, 0.1 - d), 1e-9) << "x = " << x << ", d = " << d;
  }
}

}  // namespace
}  // namespace deformplan
