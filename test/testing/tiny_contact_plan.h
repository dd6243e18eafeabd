// The tiny contact planning problem the solver tests and the hybrid-vs-L-BFGS benchmark share:
// a 12-vertex box (0.4 × 0.2 × 0.2 m, small linear modal model) resting on the ground, asked
// to move its centre of mass 5 cm along x within 12 frames of 50 ms.
#ifndef DEFORMPLAN_TEST_TESTING_TINY_CONTACT_PLAN_H_
#define DEFORMPLAN_TEST_TESTING_TINY_CONTACT_PLAN_H_

#include <memory>
#include <utility>

#include "core/world/environment.h"
#include "solvers/plan_problem.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace testing_util {

struct TinyContactPlan {
  std::unique_ptr<LinearModalModel> model = MakeSmallLinearModel();
  Environment ground = std::move(Environment::Create(GroundPlane(), {}).value());
  PlanProblem plan;

  TinyContactPlan() {
    plan.model = model.get();
    plan.environment = &ground;
    plan.contact_candidates = AllVertices(*model);
    plan.friction = 0.8;
    plan.num_frames = 12;
    plan.time_step = 0.05;
    plan.gravity = Eigen::Vector3d(0, 0, -9.81);
    plan.contact_set = {0.01, 0.01};
    plan.weights.self_collision = 1.0;
    // Rest on the ground: the lowest vertex at z = 0.
    const double bottom = model->centred_rest().row(2).minCoeff();
    plan.initial = RigidPose(*model, {0, 0, -bottom}, Eigen::Vector3d::Zero());
    plan.body_size = Eigen::Vector3d(0.4, 0.2, 0.2).norm();
    plan.eom.kinetic_vertices = AllVertices(*model);
    plan.eom.kinetic_weights = Eigen::VectorXd::Ones(model->num_vertices());
    plan.eom.eom = 1.0;
    plan.eom.dmp = 0.1;
    plan.eom.force_scale = model->total_mass() * 9.81;
    // Unit-free (EnvCoefficient, ShuffleCoefficient): about the absolute weight 1 N⁻² m⁻² these
    // terms had before, (F_ref L)² ≈ 1.3e4 for this body.
    plan.weights.env = 1e4;
    plan.weights.shuffle = 1e4;
    plan.weights.collision = 100.0;
    plan.collision_margin = 0.0;
    plan.touch_distance = 0.01;
    plan.dmp.kind = DmpKind::kNonPeriodic;
    plan.dmp.num_neurons = 4;
    plan.dmp.num_outputs = model->num_modes();
    plan.dmp.t_end = plan.t_end();
    ComTargetTerm target;
    target.point = plan.initial.segment<3>(model->layout().c()) + Eigen::Vector3d(0.05, 0, 0);
    target.frame = plan.num_frames;
    target.weight = 100.0;
    plan.task.com_target = target;
  }

  // Every frame at the initial pose.
  Trajectory StaticStart() const { return plan.initial.replicate(1, plan.num_frames + 1); }
};

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_TINY_CONTACT_PLAN_H_
