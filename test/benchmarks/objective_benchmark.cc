// Cost of one evaluation of the spacetime objective's physics and task residuals with their
// Jacobians (what every LM iteration of the P-step pays), through PlanObjective and
// ceres::Problem::Evaluate, by both model paths (ModelEvaluation::kFrameCache: the terms read a
// per-frame cache filled once per evaluation point, frames in parallel; kDirect: every residual
// evaluates the model itself) at 1 and 2 threads, side by side in one run. Body: a 15-DOF RS
// model (r = 9, fast path) of a 4 × 4 × 4-cell box; 200 frames; per frame C_EOM over all
// vertices (kinetic sum unweighted, no cubature), the orientation, angular-velocity and
// COM-velocity terms, plus a final COM target. Also timed: one whole LM iteration
// (SolveLevenbergMarquardt with max_iterations = 1: two evaluations and a sparse solve).
#include <benchmark/benchmark.h>
#include <ceres/crs_matrix.h>
#include <ceres/problem.h>
#include <glog/logging.h>
#include <tbb/global_control.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/box_tet_mesh.h"
#include "core/fem/fem.h"
#include "core/model/rs_model.h"
#include "solvers/levenberg_marquardt.h"
#include "solvers/plan_objective.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/polynomial_fields.h"

namespace deformplan {
namespace {

constexpr int kCells = 4;     // 4³ cubes: 125 vertices, 384 tets.
constexpr int kModes = 9;     // r; n = 15.
constexpr int kFrames = 200;  // T.
constexpr int kCubatureElements = 48;
constexpr double kTimeStep = 0.025;

struct Setup {
  std::unique_ptr<RsModel> model;
  PlanProblem plan;
  PlanState state;
  // The trajectory and a copy nudged by 1e-9: alternating between them makes every
  // evaluation a new point (as in LM), so the cache is refilled each time.
  std::vector<Trajectory> points;
};

Setup& GetSetup() {
  static Setup* setup = [] {
    auto* s = new Setup;
    auto fem = BuildFemModel(
        MakeBoxTetMesh(Eigen::Vector3i::Constant(kCells), Eigen::Vector3d(0.4, 0.4, 0.4)),
        Material());
    CHECK(fem.ok()) << fem.status().message();
    const Eigen::MatrixXd fields = testing_util::PolynomialFields(fem.value().mesh.rest);
    const int elements = fem.value().num_tets();
    std::vector<int> cubature;
    for (int k = 0; k < kCubatureElements; ++k)
      cubature.push_back(k * elements / kCubatureElements);
    const Eigen::VectorXd cubature_weights =
        Eigen::VectorXd::Constant(kCubatureElements, double(elements) / kCubatureElements);
    auto model = RsModel::CreateFast(fem.value(), fields.leftCols(kModes), fields, cubature,
                                     cubature_weights, {});
    CHECK(model.ok()) << model.status().message();
    s->model = std::move(model).value();
    const ReducedModel& m = *s->model;
    const FrameLayout layout = m.layout();
    PlanProblem& plan = s->plan;
    plan.model = s->model.get();
    plan.num_frames = kFrames;
    plan.time_step = kTimeStep;
    plan.gravity = Eigen::Vector3d(0, 0, -9.81);
    plan.contact_set = {0.01, 0.01};
    plan.collision_margin = 0.005;
    plan.weights = {1, 1, 1, 1, 1, 1};
    plan.eom.kinetic_vertices.resize(m.num_vertices());
    for (int j = 0; j < m.num_vertices(); ++j) plan.eom.kinetic_vertices[j] = j;
    plan.eom.kinetic_weights = Eigen::VectorXd::Ones(m.num_vertices());
    plan.dmp.num_outputs = kModes;
    plan.task.orientation = OrientationTerm{Eigen::Vector3d::Zero(), {1, kFrames}, 1.0};
    plan.task.angular_velocity =
        AngularVelocityTerm{Eigen::Vector3d(0, 1.6, 0), {1, kFrames}, 1.0};
    plan.task.com_velocity = ComVelocityTerm{Eigen::Vector3d(0.4, 0, 0), {1, kFrames}, 1.0};
    plan.task.com_target = ComTargetTerm{Eigen::Vector3d(2.0, 0, 0.2), kFrames, 10.0};
    s->state.dmp_targets = Eigen::MatrixXd::Zero(kModes, kFrames);
    s->state.contacts.resize(kFrames);
    // A rolling, wobbling trajectory: every term and Jacobian is generic (non-zero).
    Trajectory frames(m.dof(), kFrames + 1);
    for (int i = 0; i <= kFrames; ++i) {
      Eigen::VectorXd p(m.dof());
      for (int k = 0; k < kModes; ++k) p[k] = 0.02 * std::sin(0.1 * i + k);
      p.segment<3>(layout.c()) = Eigen::Vector3d(0.01 * i, 0.0, 0.2 + 0.05 * std::sin(0.2 * i));
      p.segment<3>(layout.w()) = Eigen::Vector3d(0.1 * std::sin(0.05 * i), 0.04 * i, 0.0);
      frames.col(i) = p;
    }
    plan.initial = frames.col(0);
    s->points = {frames, frames};
    s->points[1].rightCols(kFrames).array() += 1e-9;
    return s;
  }();
  return *setup;
}

// One objective per model path over its own copy of the trajectory.
struct Objective {
  Trajectory frames;
  std::unique_ptr<PlanObjective> objective;
};
Objective& GetObjective(ModelEvaluation evaluation) {
  static std::map<ModelEvaluation, Objective> objectives;
  Objective& o = objectives[evaluation];
  if (o.objective == nullptr) {
    const Setup& s = GetSetup();
    o.frames = s.points[0];
    o.objective = std::make_unique<PlanObjective>(s.plan, s.state, &o.frames, evaluation);
    // Warm-up outside the timings: the first evaluation allocates the cache's storage.
    double cost = 0;
    CHECK(o.objective->problem()->Evaluate({}, &cost, nullptr, nullptr, nullptr));
    ceres::CRSMatrix jacobian;
    CHECK(o.objective->problem()->Evaluate({}, &cost, nullptr, nullptr, &jacobian));
  }
  return o;
}

ModelEvaluation PathOf(const benchmark::State& state) {
  return state.range(0) == 0 ? ModelEvaluation::kDirect : ModelEvaluation::kFrameCache;
}
std::string Label(const benchmark::State& state) {
  return std::string(state.range(0) == 0 ? "direct" : "frame_cache") +
         " threads=" + std::to_string(state.range(1));
}

void BM_ObjectiveWithJacobian(benchmark::State& state) {
  const Setup& s = GetSetup();
  Objective& o = GetObjective(PathOf(state));
  ceres::Problem::EvaluateOptions options;
  options.num_threads = static_cast<int>(state.range(1));
  double cost = 0;
  std::vector<double> residuals, gradient;
  ceres::CRSMatrix jacobian;
  // The cache fill runs on TBB's pool: hold it to the same thread count as Ceres.
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  options.num_threads);
  int point = 0;
  for (auto _ : state) {
    o.frames = s.points[point ^= 1];
    CHECK(o.objective->problem()->Evaluate(options, &cost, &residuals, &gradient, &jacobian));
    benchmark::DoNotOptimize(jacobian.values.data());
  }
  state.counters["residuals"] = static_cast<double>(residuals.size());
  state.counters["jacobian_nonzeros"] = static_cast<double>(jacobian.values.size());
  state.SetLabel(Label(state));
}

// One LM iteration of the P-step's solver from the same start each time.
void BM_LevenbergMarquardtIteration(benchmark::State& state) {
  const Setup& s = GetSetup();
  Objective& o = GetObjective(PathOf(state));
  LevenbergMarquardtOptions options;
  options.max_iterations = 1;
  options.num_threads = static_cast<int>(state.range(1));
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  options.num_threads);
  int point = 0;
  for (auto _ : state) {
    state.PauseTiming();
    o.frames = s.points[point ^= 1];
    state.ResumeTiming();
    CHECK(SolveLevenbergMarquardt(options, o.objective->problem()).ok());
  }
  state.SetLabel(Label(state));
}

// Arguments: {path (0 direct, 1 frame cache), threads}.
BENCHMARK(BM_ObjectiveWithJacobian)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_LevenbergMarquardtIteration)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    const deformplan::Setup& s = deformplan::GetSetup();
    const int blocks = deformplan::GetObjective(deformplan::ModelEvaluation::kDirect)
                           .objective->problem()
                           ->NumResidualBlocks();
    benchmark::AddCustomContext(
        "setup", "RS fast path r=" + std::to_string(deformplan::kModes) +
                     " (n=15), V=" + std::to_string(s.model->num_vertices()) +
                     ", |T|=" + std::to_string(deformplan::kCubatureElements) + " elements, " +
                     std::to_string(deformplan::kFrames) + " frames, " + std::to_string(blocks) +
                     " residual blocks (C_EOM over all vertices, orientation, angular velocity, "
                     "COM velocity per frame, final COM target) through PlanObjective; "
                     "Problem::Evaluate with Jacobian at a new point each time; paths direct "
                     "(residuals evaluate the model) and frame_cache (one cache fill per point)");
  });
}
