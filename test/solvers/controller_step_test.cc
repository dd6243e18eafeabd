#include "solvers/controller_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "residuals/eom_residual.h"
#include "solvers/plan_objective.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

// The tiny plan with its modes swinging, u_k(t) = 0.01 sin(3t + k): frames whose equations
// need a non-zero control a_i. No contacts (PlanState without forces).
struct SwingingPlan {
  testing_util::TinyContactPlan tiny;
  Trajectory frames = tiny.StaticStart();
  PlanState state;

  SwingingPlan() {
    const int r = tiny.model->num_modes();
    for (int i = 0; i <= tiny.plan.num_frames; ++i)
      for (int k = 0; k < r; ++k) frames(k, i) = 0.01 * std::sin(3 * i * tiny.plan.time_step + k);
    state.dmp_targets = Eigen::MatrixXd::Zero(r, tiny.plan.num_frames);
  }

  // a_i of every frame (r × T): the u-block of its equations without control.
  Eigen::MatrixXd UnactuatedForces() const {
    const int r = tiny.model->num_modes();
    Eigen::MatrixXd a(r, tiny.plan.num_frames);
    for (int i = 0; i < tiny.plan.num_frames; ++i) {
      const EomResidual eom(*tiny.model, tiny.plan.eom,
                            MakeEomFrameData(tiny.plan, state, i, Eigen::VectorXd::Zero(r)), i == 0);
      a.col(i) = eom.Force(EquationBlocks(frames, i).data()).head(r);
    }
    return a;
  }
};

TEST(ControllerStep, FirstStepFitsTheStartsControlsThenBlendsWithTheController) {
  SwingingPlan s;
  const Eigen::MatrixXd a = s.UnactuatedForces();
  ASSERT_GT(a.norm(), 0.0);
  ControllerStep step(s.tiny.plan, ControllerStepOptions());
  const Eigen::MatrixXd initial_targets = step.targets();
  ASSERT_TRUE(step.Step(1, s.frames, s.state).ok());
  // q_i = a_i: the arbitrary initial D_i do not pull the controls.
  EXPECT_LT((step.controls() - a).norm(), 1e-12 * a.norm());
  ASSERT_GT((initial_targets - a).norm(), 0.1 * a.norm());
  // A smooth swing that 4 neurons represent: the first fit reproduces it.
  EXPECT_LT(step.dmp_cost(), 1e-2 * a.squaredNorm()) << step.dmp_cost() << " of " << a.squaredNorm();
  const Eigen::MatrixXd fitted = step.targets();
  ASSERT_TRUE(step.Step(2, s.frames, s.state).ok());
  const double le = s.tiny.plan.eom.eom, ld = s.tiny.plan.eom.dmp;
  EXPECT_LT((step.controls() - (le * a + ld * fitted) / (le + ld)).norm(), 1e-12 * a.norm());
}

TEST(ControllerStepOptions, RejectsZeroFirstFitIterations) {
  ControllerStepOptions options;
  options.first_fit_iterations = 0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("first_fit_iterations = 0"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
