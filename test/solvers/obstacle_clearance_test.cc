#include "solvers/obstacle_clearance.h"

#include <gtest/gtest.h>

#include <utility>

#include "test/testing/test_meshes.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

// The tiny box (x ∈ [−0.2, 0.2] about its centre) slides 1 cm per frame toward a block whose
// face is at x = 0.3: its leading face ends at 0.2 + 0.12 = 0.32, 2 cm inside. The ground it
// rests on is not an obstacle.
TEST(ObstacleClearance, IsTheClosestApproachToTheMeshesNotTheGround) {
  testing_util::TinyContactPlan scene;
  EXPECT_FALSE(MinObstacleClearance(scene.plan, scene.StaticStart()).has_value());
  const Eigen::Matrix3Xd& rest = scene.model->centred_rest();
  const double front = rest.row(0).maxCoeff();
  const SurfaceMesh block = testing_meshes::MakeBoxSurface(Eigen::Vector3d(front + 0.1, -1, -1),
                                                         Eigen::Vector3d(front + 0.5, 1, 1));
  const Environment world =
      std::move(Environment::Create(GroundPlane(), {{block, MeshPose()}}).value());
  scene.plan.environment = &world;
  Trajectory frames = scene.StaticStart();
  EXPECT_NEAR(*MinObstacleClearance(scene.plan, frames), 0.1, 1e-9);
  const int x = scene.model->layout().c();
  for (int i = 0; i <= scene.plan.num_frames; ++i) frames(x, i) += 0.01 * i;
  EXPECT_NEAR(*MinObstacleClearance(scene.plan, frames), 0.1 - 0.12, 1e-9);
}

}  // namespace
}  // namespace deformplan
