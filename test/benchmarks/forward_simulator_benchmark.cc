// Wall time per step of the open-loop forward simulation (real time on the reduced
// model, docs/method.md §4): the stiff box of test/testing/stiff_box.h (0.3 × 0.2 × 0.2 m, 6 tets,
// 8 vertices of 1 kg, r = 2 stiff random modes, n = 8) on the ground, h = 10 ms, 40 steps,
// μ = 0.4, in three regimes: free fall (no contacts), resting (4 sticking contacts) and sliding
// at 1 m/s until it stops (the De Saxcé iteration needs the most QCQP solves). time_per_step is
// wall time; real time means time_per_step < h.
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <optional>
#include <utility>

#include "solvers/forward_simulator.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/stiff_box.h"

namespace deformplan {
namespace {

constexpr double kStep = 0.01;
constexpr int kSteps = 40;

// Regimes: 0 free fall (no ground), 1 resting, 2 sliding.
void BM_ForwardSimulation(benchmark::State& state) {
  const int regime = static_cast<int>(state.range(0));
  const auto model = testing_util::MakeStiffBox();
  const Environment environment =
      std::move(Environment::Create(
                    regime == 0 ? std::nullopt : std::optional<GroundPlane>(GroundPlane()), {})
                    .value());
  ForwardSimulationOptions options;
  options.time_step = kStep;
  options.friction = 0.4;
  options.contact_distance = 1e-3;
  const ForwardSimulator simulator =
      std::move(ForwardSimulator::Create(*model, environment, options).value());
  Eigen::VectorXd p_0 = Eigen::VectorXd::Zero(model->dof());
  p_0[model->layout().c() + 2] = 0.1;  // Bottom on the ground.
  Eigen::VectorXd p_previous = p_0;
  if (regime == 2) p_previous[model->layout().c()] -= 1.0 * kStep;  // 1 m/s along x.
  double solves = 0;
  for (auto _ : state) {
    const auto result = simulator.Run(p_0, p_previous, MakeZeroController(2), kSteps);
    CHECK(result.ok() && result.value().AllConverged());
    solves = 0;
    for (const SimulationStep& step : result.value().steps) solves += step.contact_solves;
  }
  // Inverted iteration-invariant rate: wall seconds per simulated step.
  state.counters["time_per_step"] = benchmark::Counter(
      kSteps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["qcqp_solves_per_step"] = solves / kSteps;
  state.SetLabel(regime == 0 ? "free fall" : regime == 1 ? "resting" : "sliding");
}

BENCHMARK(BM_ForwardSimulation)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    benchmark::AddCustomContext("setup",
                                "6-tet box, 8 vertices, r=2 (n=8), h=10 ms, 40 steps, mu=0.4, "
                                "single thread; time_per_step = wall time per step");
  });
}
