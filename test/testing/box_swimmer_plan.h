// The box swimmer (test/testing/box_swimmer.h) as a plan: in still water, 2 s of 50 ms
// frames, asked to reach a point on the x axis. The wave start's and the static start's tests.
#ifndef DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_PLAN_H_
#define DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_PLAN_H_

#include <utility>

#include <Eigen/Core>

#include "core/world/fluid_drag.h"
#include "solvers/plan_problem.h"
#include "test/testing/box_swimmer.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace testing_util {

// The 0.6 × 0.12 × 0.08 m box swimmer in still water, 2 s of 50 ms frames, asked to reach
// `target_x` on the x axis.
struct SwimmerPlan {
  testing_util::BoxSwimmer swimmer = testing_util::MakeBoxSwimmer({10, 2, 2}, 6);
  FluidDrag drag = std::move(FluidDrag::Create(*swimmer.model, swimmer.patches.triangles,
                                               Eigen::VectorXd::Ones(swimmer.patches.num_patches()),
                                               FluidDragOptions(), 0.05)
                                 .value());
  PlanProblem plan;

  explicit SwimmerPlan(double target_x) {
    const ReducedModel& model = *swimmer.model;
    plan.model = &model;
    plan.num_frames = 40;
    plan.time_step = 0.05;
    plan.contact_set = {0.01, 0.01};
    plan.initial = Eigen::VectorXd::Zero(model.dof());
    plan.gravity.setZero();
    plan.body_size = Eigen::Vector3d(0.6, 0.12, 0.08).norm();
    plan.eom.kinetic_vertices = AllVertices(model);
    plan.eom.kinetic_weights = Eigen::VectorXd::Ones(model.num_vertices());
    plan.eom.force_scale = model.total_mass();  // M · 1 m/s² without gravity.
    plan.dmp.num_outputs = model.num_modes();
    plan.external_force = &drag;
    ComTargetTerm target;
    target.point = Eigen::Vector3d(target_x, 0, 0);
    target.frame = plan.num_frames;
    target.weight = 1.0;
    plan.task.com_target = target;
  }
};

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_BOX_SWIMMER_PLAN_H_
