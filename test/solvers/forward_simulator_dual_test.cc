// The forward simulator with its contact problems solved in the dual
// (ForwardSimulationOptions::contact_dual_iterations, solvers/contact_dual_newton.h): the
// same motion as with the interior-point QCQP alone, and the QCQP fallback engages when the
// dual does not meet its tolerance or cannot be used (no compliance).
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include <glog/logging.h>

#include "solvers/forward_simulator.h"
#include "test/testing/stiff_box.h"

namespace deformplan {
namespace {

using testing_util::MakeStiffBox;

constexpr double kStep = 0.01;

struct Counts {
  int solves = 0, qcqp = 0;
};

Counts CountSolves(const ForwardSimulationResult& result) {
  Counts counts;
  for (const SimulationStep& step : result.steps) {
    counts.solves += step.contact_solves;
    counts.qcqp += step.qcqp_solves;
  }
  return counts;
}

// A box sliding at 1 m/s on the ground until friction stops it (40 steps: it slides, lands
// its contacts' modes from sliding to sticking, and rests).
ForwardSimulationResult SlideBox(int dual_iterations, double regularization = 1e-9) {
  const auto model = MakeStiffBox();
  const Environment ground = std::move(Environment::Create(GroundPlane(), {}).value());
  ForwardSimulationOptions options;
  options.time_step = kStep;
  options.friction = 0.4;
  options.contact_distance = 1e-3;
  options.contact_dual_iterations = dual_iterations;
  options.contact_regularization = regularization;
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, ground, options).value());
  Eigen::VectorXd p_0 = Eigen::VectorXd::Zero(model->dof());
  p_0[model->layout().c() + 2] = 0.1;
  Eigen::VectorXd p_previous = p_0;
  p_previous[model->layout().c()] = -1.0 * kStep;
  auto run = simulator.Run(p_0, p_previous, MakeZeroController(2), 40);
  CHECK(run.ok()) << run.status().message();
  return std::move(run).value();
}

TEST(ForwardSimulatorDual, SlidingBoxMovesAsWithTheQcqpAlone) {
  const ForwardSimulationResult qcqp = SlideBox(0);
  const ForwardSimulationResult dual = SlideBox(30);
  ASSERT_TRUE(qcqp.AllConverged()) << qcqp.BriefReport();
  ASSERT_TRUE(dual.AllConverged()) << dual.BriefReport();
  LOG(INFO) << "QCQP alone: " << qcqp.BriefReport() << "; dual: " << dual.BriefReport();
  const Counts counts = CountSolves(dual);
  // The dual solves some of the problems (measured: about 40%; the rest fall back).
  EXPECT_LT(counts.qcqp, counts.solves);
  EXPECT_EQ(CountSolves(qcqp).qcqp, CountSolves(qcqp).solves);
  // The tolerances are 1e-6 F on the forces: an acceleration error of 1e-5 m/s², 1e-9 m per
  // step of 10 ms, over 40 steps.
  EXPECT_LT((dual.trajectory - qcqp.trajectory).lpNorm<Eigen::Infinity>(), 1e-7);
}

TEST(ForwardSimulatorDual, FallsBackToTheQcqpWhenTheDualDoesNotConverge) {
  // One Newton step is too few for the first solve of a contact set (from zero force).
  const ForwardSimulationResult qcqp = SlideBox(0);
  const ForwardSimulationResult starved = SlideBox(1);
  ASSERT_TRUE(starved.AllConverged()) << starved.BriefReport();
  EXPECT_GT(CountSolves(starved).qcqp, 0);
  EXPECT_LT((starved.trajectory - qcqp.trajectory).lpNorm<Eigen::Infinity>(), 1e-7);
}

TEST(ForwardSimulatorDual, UsesTheQcqpWithoutCompliance) {
  const ForwardSimulationResult run = SlideBox(30, /*regularization=*/0.0);
  const Counts counts = CountSolves(run);
  EXPECT_GT(counts.solves, 0);
  EXPECT_EQ(counts.qcqp, counts.solves);
}

TEST(ForwardSimulatorDual, RejectsBadDualOptions) {
  ForwardSimulationOptions options;
  options.time_step = kStep;
  options.friction = 0.4;
  options.contact_distance = 1e-3;
  std::string why;
  options.contact_dual_iterations = -1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("contact_dual_iterations"), std::string::npos) << why;
  options.contact_dual_iterations = 30;
  options.contact_dual_tolerance = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("contact_dual_tolerance"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
