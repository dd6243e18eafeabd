// NaN injection through PlanProblem::external_force, the GeneralizedForce hook of C_EOM: a
// non-finite evaluation must never become the optimizer's state or reach its log.
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "solvers/hybrid_optimizer.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

using testing_util::TinyContactPlan;

// Zero force, except NaN when `poisoned` is set or when p_{i+1}'s centre of mass is past
// `x_limit` along x. Copies (WithModel, WithTimeStep) share the switch.
class PoisonedForce : public GeneralizedForce {
 public:
  PoisonedForce(int dof, int c_x, double x_limit, std::shared_ptr<std::atomic<bool>> poisoned)
      : dof_(dof), c_x_(c_x), x_limit_(x_limit), poisoned_(std::move(poisoned)) {}

  void Evaluate(const Eigen::VectorXd& p_next, const Eigen::VectorXd& /*p_now*/,
                Eigen::VectorXd* force, Eigen::MatrixXd* d_next,
                Eigen::MatrixXd* d_now) const override {
    force->setZero(dof_);
    if (d_next != nullptr) d_next->setZero(dof_, dof_);
    if (d_now != nullptr) d_now->setZero(dof_, dof_);
    if (poisoned_->load() || p_next(c_x_) > x_limit_)
      force->setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  void EvaluateAtVertices(const VertexEvaluation& /*next*/, int /*offset*/,
                          const Eigen::Matrix3Xd& /*now_positions*/, Eigen::VectorXd* force,
                          Eigen::MatrixXd* first_order,
                          Eigen::Matrix3Xd* vertex_forces) const override {
    // Only the planner's C_EOM reads this force; the forward simulator is not run here.
    force->setConstant(dof_, std::numeric_limits<double>::quiet_NaN());
    if (first_order != nullptr) first_order->setZero(dof_, dof_);
    vertex_forces->resize(3, 0);
  }
  const std::vector<int>& vertices() const override { return vertices_; }
  std::unique_ptr<GeneralizedForce> WithModel(const ReducedModel& /*model*/) const override {
    return std::make_unique<PoisonedForce>(*this);
  }
  std::unique_ptr<GeneralizedForce> WithTimeStep(double /*time_step*/) const override {
    return std::make_unique<PoisonedForce>(*this);
  }

 private:
  int dof_, c_x_;
  double x_limit_;
  std::shared_ptr<std::atomic<bool>> poisoned_;
  std::vector<int> vertices_;
};

HybridOptions FewIterations() {
  HybridOptions options;
  options.outer_iterations = 6;
  options.lm.max_iterations = 10;
  options.relative_tolerance = 0;
  return options;
}

void ExpectAllFinite(const HybridResult& r) {
  EXPECT_TRUE(r.frames.allFinite());
  for (const Eigen::Matrix3Xd& f : r.state.forces) EXPECT_TRUE(f.allFinite());
  EXPECT_TRUE(r.dmp_parameters.allFinite());
  for (const OuterIterationLog& entry : r.log) {
    EXPECT_TRUE(std::isfinite(entry.total_cost)) << "iteration " << entry.iteration;
    for (const auto& [term, cost] : entry.terms) EXPECT_TRUE(std::isfinite(cost)) << ToString(term);
  }
}

// The task pulls the centre of mass 5 cm along x; past 2 cm every evaluation is NaN, so every
// Levenberg–Marquardt step that would go there must be rejected, and the run still ends well.
TEST(HybridNumericalError, CeresRejectsStepsIntoANanRegion) {
  TinyContactPlan scene;
  const int c_x = scene.model->layout().c();
  const double x_limit = scene.plan.initial(c_x) + 0.02;
  const PoisonedForce force(scene.plan.dof(), c_x, x_limit,
                            std::make_shared<std::atomic<bool>>(false));
  scene.plan.external_force = &force;
  const StatusOr<HybridResult> result =
      RunHybridOptimizer(scene.plan, FewIterations(), scene.StaticStart());
  ASSERT_TRUE(result.ok()) << result.status().message();
  const HybridResult& r = result.value();
  EXPECT_EQ(r.status, HybridStatus::kMaxIterations) << r.message;
  ASSERT_EQ(r.log.size(), 6u);
  ExpectAllFinite(r);
  EXPECT_LE(r.frames.row(c_x).maxCoeff(), x_limit);
  EXPECT_GT(r.frames.row(c_x).maxCoeff(), scene.plan.initial(c_x) + 0.005);  // It did move.
}

// From the third outer iteration on every C_EOM evaluation is NaN: the Q-step's controls (from
// C_EOM) are the first to see it, so the loop stops with kNumericalError naming the W-step and
// returns the state after iteration 2, controller included.
TEST(HybridNumericalError, StopsNamingTheTermAndKeepsTheLastFiniteState) {
  TinyContactPlan scene;
  auto poisoned = std::make_shared<std::atomic<bool>>(false);
  const PoisonedForce force(scene.plan.dof(), scene.model->layout().c(),
                            std::numeric_limits<double>::infinity(), poisoned);
  scene.plan.external_force = &force;
  // The progress callback runs after each finished iteration; the poison starts after the 2nd.
  const auto progress = [&](const OuterIterationLog& entry) {
    if (entry.iteration == 1) poisoned->store(true);
  };
  const StatusOr<HybridResult> result =
      RunHybridOptimizer(scene.plan, FewIterations(), scene.StaticStart(), progress);
  ASSERT_TRUE(result.ok()) << result.status().message();
  const HybridResult& r = result.value();
  EXPECT_EQ(r.status, HybridStatus::kNumericalError);
  EXPECT_STREQ(ToString(r.status), "numerical_error");
  EXPECT_NE(r.message.find("W-step: the controller is not finite"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("iteration 3"), std::string::npos) << r.message;
  EXPECT_EQ(r.log.size(), 2u);
  ExpectAllFinite(r);
  EXPECT_GT((r.frames - scene.StaticStart()).norm(), 0);  // Iterations 1 and 2 moved it.
}

// A start whose objective is not finite is refused before any step, naming the term.
TEST(HybridNumericalError, RefusesANonFiniteStart) {
  TinyContactPlan scene;
  const PoisonedForce force(scene.plan.dof(), scene.model->layout().c(), -1e9,
                            std::make_shared<std::atomic<bool>>(false));
  scene.plan.external_force = &force;
  const StatusOr<HybridResult> result =
      RunHybridOptimizer(scene.plan, FewIterations(), scene.StaticStart());
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("the starting trajectory's eom cost is not finite"),
            std::string::npos)
      << result.status().message();
  Trajectory start = scene.StaticStart();
  start(0, 3) = std::numeric_limits<double>::infinity();
  scene.plan.external_force = nullptr;
  const StatusOr<HybridResult> infinite = RunHybridOptimizer(scene.plan, FewIterations(), start);
  ASSERT_FALSE(infinite.ok());
  EXPECT_NE(infinite.status().message().find("frame 3, coordinate 0 is not finite"),
            std::string::npos)
      << infinite.status().message();
}

}  // namespace
}  // namespace deformplan
