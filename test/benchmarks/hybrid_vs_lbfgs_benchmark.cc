// The paper's Table 4.1 comparison on our tiny contact scene: the hybrid optimizer against the
// L-BFGS baseline on the same objective C (Q eliminated) from the same static start. Each run
// is timed once (Iterations(1)); the counters give the cost reached, the solver iterations
// (hybrid: outer iterations; L-BFGS: iterations over all restarts) and, for L-BFGS, the
// objective evaluations. The machine's load average is printed with the context.
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <cstdio>
#include <string>

#include "solvers/hybrid_optimizer.h"
#include "solvers/lbfgs_baseline.h"
#include "solvers/plan_metrics.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/tiny_contact_plan.h"

namespace deformplan {
namespace {

using testing_util::TinyContactPlan;

void SetCommonCounters(benchmark::State& state, const PlanProblem& plan, double cost,
                       int iterations, const Trajectory& frames, const PlanState& plan_state) {
  const PlanMetrics metrics = ComputePlanMetrics(plan, frames, plan_state);
  state.counters["cost"] = cost;
  state.counters["iterations"] = iterations;
  state.counters["com_error_m"] = metrics.task_errors.at("com_target").value;
  state.counters["rigid_ratio"] = metrics.rigid_residual_ratio;
}

// Argument: outer iterations.
void BM_Hybrid(benchmark::State& state) {
  TinyContactPlan scene;
  HybridOptions options;
  options.outer_iterations = static_cast<int>(state.range(0));
  options.lm.max_iterations = 10;
  options.relative_tolerance = 0;  // Run every iteration asked for.
  options.lm.num_threads = 1;
  for (auto _ : state) {
    const StatusOr<HybridResult> result =
        RunHybridOptimizer(scene.plan, options, scene.StaticStart());
    CHECK(result.ok()) << result.status().message();
    const HybridResult& r = result.value();
    SetCommonCounters(state, scene.plan, r.log.back().total_cost, static_cast<int>(r.log.size()),
                      r.frames, r.state);
  }
}
BENCHMARK(BM_Hybrid)->Arg(5)->Arg(15)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Arguments: L-BFGS iterations in all, iterations per run between contact-set updates, and 1
// to switch the tolerances off (0: the defaults, function tolerance 1e-8).
void BM_Lbfgs(benchmark::State& state) {
  TinyContactPlan scene;
  LbfgsBaselineOptions options;
  options.max_iterations = static_cast<int>(state.range(0));
  options.lbfgs.max_iterations = static_cast<int>(state.range(1));
  if (state.range(2) != 0) {  // Run every iteration: no tolerance stops L-BFGS.
    options.lbfgs.function_tolerance = 0;
    options.lbfgs.gradient_tolerance = 0;
    options.lbfgs.parameter_tolerance = 0;
  }
  for (auto _ : state) {
    const StatusOr<LbfgsBaselineResult> result =
        RunLbfgsBaseline(scene.plan, options, scene.StaticStart());
    CHECK(result.ok()) << result.status().message();
    const LbfgsBaselineResult& r = result.value();
    SetCommonCounters(state, scene.plan, r.log.back().total_cost, static_cast<int>(r.log.size()),
                      r.frames, r.state);
    state.counters["evaluations"] = r.evaluations;
    state.counters["restarts"] = r.restarts;
    state.counters["gradient_max"] = r.gradient_max_norm;
    state.SetLabel(ToString(r.status));
  }
}
BENCHMARK(BM_Lbfgs)
    ->Args({150, 25, 0})
    ->Args({1500, 25, 0})
    ->Args({1500, 100, 0})
    ->Args({5000, 100, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

std::string LoadAverage() {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) != 3) return "unknown";
  char text[64];
  std::snprintf(text, sizeof(text), "%.2f %.2f %.2f", load[0], load[1], load[2]);
  return text;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  const int exit_code = deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    benchmark::AddCustomContext(
        "scene",
        "box 0.4x0.2x0.2 m, 12 vertices, linear modal r=3 (n=9), T=12 frames x 50 ms, "
        "ground contact (mu 0.8), com target +5 cm at the last frame; static start");
    benchmark::AddCustomContext(
        "solvers",
        "hybrid: LM 10 its/outer, 1 thread, QCQP f-step, DMP fit; lbfgs: joint over "
        "P, cone-parameterized f, W; Ceres L-BFGS rank 20, Wolfe; 1 thread");
    benchmark::AddCustomContext("load_average_at_start", deformplan::LoadAverage());
  });
  if (exit_code == 0) std::printf("load average at end: %s\n", deformplan::LoadAverage().c_str());
  return exit_code;
}
