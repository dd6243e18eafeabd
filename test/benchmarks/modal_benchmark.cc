// Precompute cost of a body: FEM, 20 linear modes, modal derivatives and the extended basis on
// structured box meshes (~30k tets is the target size), plus a free-free beam
// convergence study against Euler–Bernoulli. Run:
//   build/test/benchmarks/deformplan_modal_benchmark
// Each stage's wall time is a counter (seconds); one iteration per size, the stages are
// seconds long.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include "core/mesh/box_tet_mesh.h"
#include "core/fem/fem.h"
#include "core/fem/modal_analysis.h"
#include "core/fem/modal_derivatives.h"
#include "core/math/sparse_spd_solver.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A 2.5 × 2 × 1 m box of (5n/2) × 2n × n cubes (6 tets each), E = 1e5 Pa, ν = 0.4, ρ = 1000.
void BM_Precompute(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int num_modes = static_cast<int>(state.range(1));
  const TetMesh mesh = MakeBoxTetMesh({5 * n / 2, 2 * n, n}, {2.5, 2.0, 1.0});
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const FemModel model = BuildFemModel(mesh, Material()).value();
    const double fem_seconds = SecondsSince(start);

    start = std::chrono::steady_clock::now();
    ModalAnalysisOptions options;
    options.num_modes = num_modes;
    const LinearModes modes = ComputeLinearModes(model, options).value();
    const double modes_seconds = SecondsSince(start);

    start = std::chrono::steady_clock::now();
    const ModalDerivatives derivatives = ComputeModalDerivatives(model, modes.modes).value();
    const double derivatives_seconds = SecondsSince(start);

    start = std::chrono::steady_clock::now();
    const Eigen::MatrixXd basis =
        BuildExtendedBasis(model, modes, derivatives, ExtendedBasisOptions()).value();
    const double basis_seconds = SecondsSince(start);

    state.counters["tets"] = model.num_tets();
    state.counters["dofs"] = 3 * model.num_vertices();
    state.counters["fem_s"] = fem_seconds;
    state.counters["modes_s"] = modes_seconds;
    state.counters["spectra_ops"] = modes.num_operations;
    state.counters["deriv_rhs_s"] = derivatives.rhs_seconds;
    state.counters["deriv_factor_s"] = derivatives.factor_seconds;
    state.counters["deriv_solve_s"] = derivatives.solve_seconds;
    state.counters["deriv_total_s"] = derivatives_seconds;
    state.counters["basis_s"] = basis_seconds;
    state.counters["basis_cols"] = basis.cols();
    state.counters["total_s"] = fem_seconds + modes_seconds + derivatives_seconds + basis_seconds;
    state.counters["f1_hz"] = modes.frequencies_hz(0);
  }
}
// n = 8: 20 × 16 × 8 cells (15 360 tets); n = 10: 25 × 20 × 10 (30 000 tets, the target).
BENCHMARK(BM_Precompute)
    ->ArgNames({"n", "modes"})
    ->Args({8, 20})
    ->Args({10, 20})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// Free-free beam 1 m × 5 cm × 5 cm (E = 1e6 Pa, ν = 0, ρ = 1000) with n cells across and 20 n
// along: relative error of the first bending frequency against Euler–Bernoulli,
// f₁ = (4.7300407)² / (2π L²) · √(E I / (ρ A)).
void BM_BeamConvergence(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Material material;
  material.youngs_modulus = 1e6;
  material.poisson_ratio = 0.0;
  const double length = 1.0, side = 0.05, beta_l = 4.730040745;
  const double expected = beta_l * beta_l / (2 * 3.14159265358979323846 * length * length) *
                          std::sqrt(material.youngs_modulus * side * side / 12.0 / material.density);
  for (auto _ : state) {
    const FemModel model =
        BuildFemModel(MakeBoxTetMesh({20 * n, n, n}, {length, side, side}), material).value();
    ModalAnalysisOptions options;
    options.num_modes = 2;
    const LinearModes modes = ComputeLinearModes(model, options).value();
    state.counters["dofs"] = 3 * model.num_vertices();
    state.counters["f1_hz"] = modes.frequencies_hz(0);
    state.counters["f2_hz"] = modes.frequencies_hz(1);
    state.counters["euler_bernoulli_hz"] = expected;
    state.counters["f1_error_pct"] = 100 * (modes.frequencies_hz(0) / expected - 1);
  }
}
BENCHMARK(BM_BeamConvergence)->ArgName("n")->DenseRange(2, 8)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    std::printf("deformplan modal precompute benchmark; CHOLMOD %s; machine: %u hardware threads\n",
                deformplan::SparseSpdSolver::HasCholmod() ? "linked" : "not linked",
                std::thread::hardware_concurrency());
  });
}
