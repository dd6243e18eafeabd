// Cost of the W-step: one C_DMP evaluation with its gradient, and one multi-start restart
// (every candidate runs 5 L-BFGS iterations), over T frames, N neurons and r outputs.
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "solvers/dmp_fit.h"
#include "solvers/period_multistart.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

struct Setup {
  Dmp dmp;
  Eigen::VectorXd times;
  Eigen::MatrixXd targets;
};

// Targets: smooth periodic signals (period 3 s) sampled at h = 0.05 s.
Setup MakeSetup(const benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  DmpShape shape;
  shape.num_neurons = static_cast<int>(state.range(1));
  shape.num_outputs = static_cast<int>(state.range(2));
  Setup setup{Dmp(shape), Eigen::VectorXd::LinSpaced(frames, 0.0, (frames - 1) * 0.05),
              Eigen::MatrixXd(frames, shape.num_outputs)};
  for (int i = 0; i < frames; ++i) {
    for (int k = 0; k < shape.num_outputs; ++k) {
      setup.targets(i, k) = std::sin(2 * M_PI * setup.times[i] / 3.0 + k);
    }
  }
  return setup;
}

std::string Label(const benchmark::State& state) {
  return "T=" + std::to_string(state.range(0)) + " N=" + std::to_string(state.range(1)) +
         " r=" + std::to_string(state.range(2));
}

void BM_DmpFitCostAndGradient(benchmark::State& state) {
  const Setup setup = MakeSetup(state);
  const Eigen::VectorXd w = setup.dmp.InitialParameters({});
  Eigen::VectorXd gradient;
  for (auto _ : state) {
    benchmark::DoNotOptimize(DmpFitCost(setup.dmp, setup.targets, setup.times, w, &gradient));
  }
  state.SetLabel(Label(state));
}

void BM_MultiStartRestart(benchmark::State& state) {
  const Setup setup = MakeSetup(state);
  const PeriodMultiStartOptions options;  // 25 candidates, 5 L-BFGS iterations each.
  for (auto _ : state) {
    PeriodMultiStart multistart(setup.dmp, options, setup.dmp.InitialParameters({}));
    benchmark::DoNotOptimize(multistart.Step(0, setup.targets, setup.times).ok());
  }
  state.SetLabel(Label(state) + ", 25 candidates x 5 L-BFGS iterations");
}

BENCHMARK(BM_DmpFitCostAndGradient)
    ->ArgNames({"T", "N", "r"})
    ->Args({200, 8, 10})
    ->Args({200, 8, 30})
    ->Args({400, 16, 30})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MultiStartRestart)
    ->ArgNames({"T", "N", "r"})
    ->Args({200, 8, 10})
    ->Args({200, 8, 30})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) { return deformplan::testing_util::RunBenchmarkMain(argc, argv); }
