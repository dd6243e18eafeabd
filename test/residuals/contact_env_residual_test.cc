#include "residuals/contact_env_residual.h"

#include <gtest/gtest.h>

#include "test/testing/cost_function_checker.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

using testing_util::ExpectJacobiansMatchFiniteDifferences;

Environment TiltedGround() {
  GroundPlane ground;
  ground.normal = Eigen::Vector3d(0.1, -0.2, 1.0);
  ground.height = -0.05;
  return std::move(Environment::Create(ground, {}).value());
}

TEST(ContactEnvResidual, JacobiansMatchFiniteDifferences) {
  const auto model = testing_util::MakeSmallLinearModel();
  const Environment ground = TiltedGround();
  std::mt19937 rng(2);
  for (int vertex : {0, 5, 11}) {
    ContactEnvResidual residual(*model, ground, vertex, 3.0, 2.0);
    Eigen::VectorXd p = testing_util::RandomVector(model->dof(), 0.3, &rng);
    p[model->layout().c() + 2] += 0.4;  // Above and below the plane across vertices.
    ExpectJacobiansMatchFiniteDifferences(residual, {p});
  }
}

TEST(ContactEnvResidual, IsForceTimesHeightAboveTheGround) {
  const auto model = testing_util::MakeSmallLinearModel();
  const Environment ground = std::move(Environment::Create(GroundPlane(), {}).value());
  const Eigen::VectorXd p = testing_util::RigidPose(*model, {0, 0, 0.3}, Eigen::Vector3d::Zero());
  VertexEvaluation eval;
  model->EvaluateVertices(p, {4}, Derivatives::kNone, &eval);
  ContactEnvResidual residual(*model, ground, 4, 5.0, 4.0);
  double r = 0;
  const double* blocks[] = {p.data()};
  ASSERT_TRUE(residual.Evaluate(blocks, &r, nullptr));
  EXPECT_NEAR(r, 2.0 * 5.0 * eval.positions(2, 0), 1e-12);
  EXPECT_GT(eval.positions(2, 0), 0.1);  // The vertex really is off the ground.
}

}  // namespace
}  // namespace deformplan
