#include "solvers/controller_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "residuals/eom_residual.h"
#include "solvers/plan_objective.h"
#include "solvers/modal_scale.h"
#include "test/testing/box_swimmer_plan.h"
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

// The box swimmer at rest in still water (periodic DMP, 8 neurons): every a_i is zero.
struct RestingSwimmer {
  testing_util::SwimmerPlan s{-1.0};
  Trajectory frames = s.plan.initial.replicate(1, s.plan.num_frames + 1);
  PlanState state;
  RestingSwimmer() {
    state.dmp_targets = Eigen::MatrixXd::Zero(s.plan.model->num_modes(), s.plan.num_frames);
  }
};

// The static start's stationary point (issue 11): fitted to zero controls the exact β solve
// leaves D ≡ 0. Without fit_start the initial controller survives the first Step and is what
// the first P-step's u-rows follow.
TEST(ControllerStep, WithoutFitStartTheInitialControllerSurvivesTheFirstStep) {
  RestingSwimmer rest;
  ControllerStepOptions options;
  options.excitation = 0.05;
  options.fit_start = true;
  ControllerStep fitting(rest.s.plan, options);
  ASSERT_GT(fitting.targets().norm(), 0.0);
  ASSERT_TRUE(fitting.Step(0, rest.frames, rest.state).ok());
  EXPECT_EQ(fitting.controls().norm(), 0.0);  // a_i = 0 at rest.
  EXPECT_LT(fitting.targets().norm(), 1e-12);  // The seed's W erased.

  options.fit_start = false;
  ControllerStep keeping(rest.s.plan, options);
  const Eigen::VectorXd initial_w = keeping.parameters();
  const Eigen::MatrixXd initial_d = keeping.targets();
  ASSERT_TRUE(keeping.Step(0, rest.frames, rest.state).ok());
  EXPECT_TRUE((keeping.parameters().array() == initial_w.array()).all());
  EXPECT_TRUE((keeping.targets().array() == initial_d.array()).all());
  const double le = rest.s.plan.eom.eom, ld = rest.s.plan.eom.dmp;
  EXPECT_LT((keeping.controls() - ld / (le + ld) * initial_d).norm(), 1e-12 * initial_d.norm());
  // The second Step fits: W changes.
  ASSERT_TRUE(keeping.Step(1, rest.frames, rest.state).ok());
  EXPECT_GT((keeping.parameters() - initial_w).norm(), 0.0);
}

// β_n of output k = U(−1, 1) · excitation · L · K_kk / (√r d_k): the same draw as without
// excitation, rescaled per output.
TEST(ControllerStep, ExcitationScalesBetaToTheBodysStiffness) {
  RestingSwimmer rest;
  const PlanProblem& plan = rest.s.plan;
  ControllerStepOptions options;
  const ControllerStep plain(plan, options);
  options.excitation = 0.05;
  const ControllerStep excited(plan, options);
  const Dmp dmp(plan.dmp);
  const int r = dmp.num_outputs();
  const ModalScales scales = ComputeModalScales(*plan.model, plan.initial);
  for (int n = 0; n < dmp.num_neurons(); ++n)
    for (int k = 0; k < r; ++k) {
      const double drawn = plain.parameters()[dmp.beta_index(n) + k] / options.init.beta_scale;
      ASSERT_LE(std::abs(drawn), 1.0);
      const double expected = drawn * 0.05 * plan.body_size * scales.stiffness[k] /
                              (std::sqrt(double(r)) * scales.displacement[k]);
      EXPECT_NEAR(excited.parameters()[dmp.beta_index(n) + k], expected,
                  1e-12 * std::abs(expected)) << n << " " << k;
    }
  // α and μ untouched.
  EXPECT_TRUE((excited.parameters().head(2 * dmp.num_neurons()).array() ==
               plain.parameters().head(2 * dmp.num_neurons()).array()).all());
}

// The automatic grid's first candidate, the front before any Step, has two periods in the
// horizon: τ = T h / 2.
TEST(ControllerStep, AutomaticGridStartsAtTwoPeriodsPerHorizon) {
  RestingSwimmer rest;
  ControllerStepOptions options;
  options.automatic_grid = true;
  const ControllerStep step(rest.s.plan, options);
  EXPECT_NEAR(step.tau(), rest.s.plan.t_end() / 2, 1e-12);
  EXPECT_EQ(step.num_candidates(), options.multistart.num_candidates);
}

// The automatic grid's last candidate (initial_position 1 puts it in front): the first mode
// or a period of four frames, whichever is faster, or the four frames with grid_to_resolution.
TEST(ControllerStep, AutomaticGridEndsAtTheFirstModeOrAtFourFrames) {
  RestingSwimmer rest;
  const PlanProblem& plan = rest.s.plan;
  const double first_mode = ComputeModalScales(*plan.model, plan.initial).frequency.minCoeff();
  const double resolution = M_PI / (2 * plan.time_step);
  // The premise: this body's first mode is inside the grid, below the resolution.
  ASSERT_GT(first_mode, 4 * M_PI / plan.t_end());
  ASSERT_LT(first_mode, resolution);
  ControllerStepOptions options;
  options.automatic_grid = true;
  options.multistart.initial_position = 1;
  EXPECT_NEAR(ControllerStep(plan, options).tau(), 2 * M_PI / first_mode, 1e-9);
  options.grid_to_resolution = true;
  EXPECT_NEAR(ControllerStep(plan, options).tau(), 4 * plan.time_step, 1e-9);
}

// A body whose first mode rings slower than two periods per horizon (the fish of
// scenes/fish_swim.json) gets the grid up to four frames, not n copies of its first period.
TEST(ControllerStep, AutomaticGridOfABodyTooSoftForTheHorizonEndsAtFourFrames) {
  RestingSwimmer rest;
  PlanProblem plan = rest.s.plan;
  const double first_mode = ComputeModalScales(*plan.model, plan.initial).frequency.minCoeff();
  // The same frames over one and a half first periods: two periods per horizon is then
  // faster than the mode.
  plan.time_step = 1.5 * (2 * M_PI / first_mode) / plan.num_frames;
  ASSERT_LT(first_mode, 4 * M_PI / plan.t_end());
  ControllerStepOptions options;
  options.automatic_grid = true;
  options.multistart.initial_position = 1;
  const ControllerStep step(plan, options);
  EXPECT_NEAR(step.tau(), 4 * plan.time_step, 1e-9);
  options.multistart.initial_position = 0;
  EXPECT_NEAR(ControllerStep(plan, options).tau(), plan.t_end() / 2, 1e-9);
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
