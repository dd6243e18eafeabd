// The whole precompute pipeline (core/body/precompute.h) on a real asset at the target size:
// /usr/share/assimp/models/3DS/fels.3ds (a rock, 768 triangles) voxelized to about 30k tets,
// 20 modes, all modal derivatives and the extended basis (the target: < 30 s in total
// on the 2-core machine); then the same with both cubature sets on a basis of 20 derivatives
// (with all 210, m = 230 makes the reconstruction training data 8·m·S·E ≈ 2.4 GB and the
// greedy trainer stops at its 1000-element cap after ~400 s). Run:
//   build/test/benchmarks/deformplan_precompute_benchmark
// Each stage's wall and CPU seconds are counters; one iteration per configuration.
// Measured (2 shared cores, load average ~2, 32 712 tets): no cubature, m = 230: 7.3 s wall,
// 7.3 s CPU (modal derivatives 3.4 s, modes 2.1 s, extended basis 1.0 s, FEM 0.8 s); with
// both cubature sets on m = 40: 11.6 s wall, 11.5 s CPU (cubature 5.7 s). Under a load of ~6
// the first took 12.4 s wall for 8.0 s CPU.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "core/body/precompute.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

const char kRock[] = DEFORMPLAN_ASSIMP_MODELS "/3DS/fels.3ds";

// range(0): voxel resolution; range(1): 1 to train the cubature sets; range(2): modal
// derivative columns kept (-1: all r(r+1)/2 = 210).
void BM_PrecomputeRock(benchmark::State& state) {
  PrecomputeOptions options;
  options.import.units.mode = MeshScaleOptions::Mode::kTargetDiagonal;
  options.import.units.target_diagonal_m = 1.0;
  options.tetrahedralize.voxel.resolution = static_cast<int>(state.range(0));
  options.modes.num_modes = 20;
  options.cubature = state.range(1) != 0;
  if (state.range(2) >= 0) options.extended_basis.max_derivatives = state.range(2);
  for (auto _ : state) {
    PrecomputeReport report;
    const StatusOr<Body> body = PrecomputeFromFile(kRock, options, &report);
    if (!body.ok()) {
      state.SkipWithError(body.status().message().c_str());
      return;
    }
    double wall = 0, cpu = 0;
    for (const StageTiming& t : report.timings) {
      state.counters[t.stage + "_s"] = t.wall_seconds;
      state.counters[t.stage + "_cpu_s"] = t.cpu_seconds;
      wall += t.wall_seconds;
      cpu += t.cpu_seconds;
    }
    state.counters["total_s"] = wall;
    state.counters["total_cpu_s"] = cpu;
    state.counters["tets"] = report.num_tets;
    state.counters["vertices"] = report.num_vertices;
    state.counters["basis_m"] = report.extended_basis_columns;
    std::printf(
        "fels.3ds, diagonal 1 m, voxel resolution %d: %d tets, %d vertices, r = 20, "
        "m = %d, cubature %s: total %.2f s wall, %.2f s CPU\n",
        options.tetrahedralize.voxel.resolution, report.num_tets, report.num_vertices,
        report.extended_basis_columns, options.cubature ? "on" : "off", wall, cpu);
    for (const CubatureSetReport& set : report.cubature) {
      std::printf("  cubature %s: %d of %d, held-out error %.3g, %.2f s\n", set.name.c_str(),
                  set.num_selected, set.num_items, set.heldout_error, set.seconds);
    }
  }
}
BENCHMARK(BM_PrecomputeRock)
    ->Args({23, 0, -1})
    ->Args({23, 1, 20})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) { return deformplan::testing_util::RunBenchmarkMain(argc, argv); }
