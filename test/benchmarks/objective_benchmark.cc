// Cost of one evaluation of the spacetime objective's physics and task residuals with their
// Jacobians (what every LM iteration of the P-step pays), through ceres::Problem::Evaluate, at
// 1 and 2 threads. Body: a 15-DOF RS model (r = 9, fast path) of a 4 × 4 × 4-cell box; 200
// frames; per frame C_EOM over all vertices (kinetic sum unweighted, no cubature), the
// orientation, angular-velocity and COM-velocity terms, plus a final COM target. The same
// evaluation is also timed inside one LM iteration of ceres::Solve (Ceres' own clocks).
#include <benchmark/benchmark.h>
#include <ceres/crs_matrix.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <glog/logging.h>

#include <memory>
#include <string>
#include <vector>

#include "core/box_tet_mesh.h"
#include "core/fem.h"
#include "core/rs_model.h"
#include "residuals/angular_velocity_residual.h"
#include "residuals/eom_residual.h"
#include "residuals/linear_task_residual.h"
#include "residuals/orientation_residual.h"

namespace deformplan {
namespace {

constexpr int kCells = 4;     // 4³ cubes: 125 vertices, 384 tets.
constexpr int kModes = 9;     // r; n = 15.
constexpr int kFrames = 200;  // T.
constexpr int kCubatureElements = 48;
constexpr double kTimeStep = 0.025;

// Degree-1 and -2 monomials of the rest position times each axis: 27 smooth fields, 3V × 27
// (timing does not depend on the basis values).
Eigen::MatrixXd PolynomialFields(const Eigen::Matrix3Xd& rest) {
  const int v = static_cast<int>(rest.cols());
  const Eigen::Vector3d lo = rest.rowwise().minCoeff(), hi = rest.rowwise().maxCoeff();
  Eigen::MatrixXd fields = Eigen::MatrixXd::Zero(3 * v, 27);
  for (int j = 0; j < v; ++j) {
    const Eigen::Vector3d x = (rest.col(j) - lo).cwiseQuotient(hi - lo);
    std::vector<double> monomials = {x[0], x[1], x[2]};
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) monomials.push_back(x[a] * x[b]);
    for (int m = 0; m < 9; ++m)
      for (int axis = 0; axis < 3; ++axis) fields(3 * j + axis, 3 * m + axis) = monomials[m];
  }
  return fields;
}

struct Setup {
  std::unique_ptr<RsModel> model;
  EomWeights weights;
  std::vector<Eigen::VectorXd> frames;  // p_0 … p_T.
  std::unique_ptr<ceres::Problem> problem;
  int num_residual_blocks = 0;
};

Setup& GetSetup() {
  static Setup* setup = [] {
    auto* s = new Setup;
    auto fem = BuildFemModel(
        MakeBoxTetMesh(Eigen::Vector3i::Constant(kCells), Eigen::Vector3d(0.4, 0.4, 0.4)),
        Material());
    CHECK(fem.ok()) << fem.status().message();
    const Eigen::MatrixXd fields = PolynomialFields(fem.value().mesh.rest);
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
    s->weights.kinetic_vertices.resize(m.num_vertices());
    for (int j = 0; j < m.num_vertices(); ++j) s->weights.kinetic_vertices[j] = j;
    s->weights.kinetic_weights = Eigen::VectorXd::Ones(m.num_vertices());
    // A rolling, wobbling trajectory: every term and Jacobian is generic (non-zero).
    for (int i = 0; i <= kFrames; ++i) {
      Eigen::VectorXd p(m.dof());
      for (int k = 0; k < kModes; ++k) p[k] = 0.02 * std::sin(0.1 * i + k);
      p.segment<3>(layout.c()) = Eigen::Vector3d(0.01 * i, 0.0, 0.2 + 0.05 * std::sin(0.2 * i));
      p.segment<3>(layout.w()) = Eigen::Vector3d(0.1 * std::sin(0.05 * i), 0.04 * i, 0.0);
      s->frames.push_back(p);
    }
    ceres::Problem::Options options;
    s->problem = std::make_unique<ceres::Problem>(options);
    ceres::Problem& problem = *s->problem;
    for (Eigen::VectorXd& p : s->frames) problem.AddParameterBlock(p.data(), m.dof());
    for (int i = 0; i < kFrames; ++i) {
      EomFrameData frame{kTimeStep, Eigen::VectorXd::Zero(kModes), {}, Eigen::Matrix3Xd(3, 0)};
      const bool first = i == 0;
      std::vector<double*> blocks = {s->frames[i + 1].data(), s->frames[i].data()};
      if (!first) blocks.push_back(s->frames[i - 1].data());
      problem.AddResidualBlock(new EomResidual(m, s->weights, frame, first), nullptr, blocks);
      problem.AddResidualBlock(new OrientationResidual(layout, Eigen::Vector3d::Zero(), 1.0),
                               nullptr, s->frames[i + 1].data());
      problem.AddResidualBlock(
          new AngularVelocityResidual(layout, Eigen::Vector3d(0, 1.6, 0), kTimeStep, 1.0), nullptr,
          s->frames[i + 1].data(), s->frames[i].data());
      problem.AddResidualBlock(
          MakeComVelocityResidual(layout, Eigen::Vector3d(0.4, 0, 0), kTimeStep, 1.0).release(),
          nullptr, s->frames[i + 1].data(), s->frames[i].data());
    }
    problem.AddResidualBlock(
        MakeComTargetResidual(layout, Eigen::Vector3d(2.0, 0, 0.2), 10.0).release(), nullptr,
        s->frames.back().data());
    problem.SetParameterBlockConstant(s->frames[0].data());  // The initial state is given.
    s->num_residual_blocks = problem.NumResidualBlocks();
    return s;
  }();
  return *setup;
}

void BM_ObjectiveWithJacobian(benchmark::State& state) {
  const Setup& s = GetSetup();
  ceres::Problem::EvaluateOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  double cost = 0;
  std::vector<double> residuals, gradient;
  ceres::CRSMatrix jacobian;
  for (auto _ : state) {
    CHECK(s.problem->Evaluate(options, &cost, &residuals, &gradient, &jacobian));
    benchmark::DoNotOptimize(jacobian.values.data());
  }
  state.counters["residuals"] = static_cast<double>(residuals.size());
  state.counters["jacobian_nonzeros"] = static_cast<double>(jacobian.values.size());
  state.SetLabel("threads=" + std::to_string(options.num_threads));
}

// The same evaluation inside the LM solver (the P-step's path): one ceres::Solve iteration,
// timed by Ceres' own residual + Jacobian evaluation clocks; the trajectory is restored after
// each solve so every iteration evaluates at the same point.
void BM_SolverEvaluation(benchmark::State& state) {
  Setup& s = GetSetup();
  const std::vector<Eigen::VectorXd> saved = s.frames;
  ceres::Solver::Options options;
  options.max_num_iterations = 1;
  options.num_threads = static_cast<int>(state.range(0));
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.logging_type = ceres::SILENT;
  for (auto _ : state) {
    ceres::Solver::Summary summary;
    ceres::Solve(options, s.problem.get(), &summary);
    state.SetIterationTime(summary.residual_evaluation_time_in_seconds +
                           summary.jacobian_evaluation_time_in_seconds);
    state.PauseTiming();
    for (size_t i = 0; i < saved.size(); ++i) s.frames[i] = saved[i];
    state.ResumeTiming();
  }
  state.SetLabel("threads=" + std::to_string(options.num_threads));
}

BENCHMARK(BM_SolverEvaluation)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK(BM_ObjectiveWithJacobian)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);
  benchmark::Initialize(&argc, argv);
  const deformplan::Setup& s = deformplan::GetSetup();
  benchmark::AddCustomContext(
      "setup", "RS fast path r=" + std::to_string(deformplan::kModes) +
                   " (n=15), V=" + std::to_string(s.model->num_vertices()) +
                   ", |T|=" + std::to_string(deformplan::kCubatureElements) + " elements, " +
                   std::to_string(deformplan::kFrames) + " frames, " +
                   std::to_string(s.num_residual_blocks) +
                   " residual blocks (C_EOM over all vertices, orientation, angular velocity, "
                   "COM velocity per frame, final COM target), Problem::Evaluate with Jacobian");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
