// Fluid drag: full sum over the surface patches vs the trained drag cubature. Setup: the
// swimmer of scenes/meshes/swimmer.obj (ellipsoid, semi-axes 0.3 × 0.06 × 0.04 m) voxelized:
// the cubes of a 60 × 12 × 8 grid over its bounding box whose centres lie inside it (see
// test/testing/box_swimmer.h; E = 2e4 Pa, ν = 0.45, ρ = 1000 kg/m³; sizes printed in the
// label), r = 8 linear modes (n = 14), water at rest, h = 0.05 s. Drag cubature: greedy NNLS
// at training tolerance 3 % (for a 5 % held-out target; held-out errors run above training),
// trained on 800 sampled steps (SampleDragPosePairs: modal_scale 0.2, modal_rate 1, rotation
// 1 rad, 0.3 m/s, 1 rad/s), held-out error on 50 others. The timed
// call is FluidDrag::Evaluate for one step, force only or with both n × n Jacobians.
//
// Run: ./build/test/benchmarks/deformplan_drag_benchmark
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <chrono>
#include <memory>
#include <string>

#include "core/cubature/drag_cubature.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/box_swimmer.h"

namespace deformplan {
namespace {

constexpr double kTimeStep = 0.05;

struct Setup {
  testing_util::BoxSwimmer swimmer;
  std::unique_ptr<FluidDrag> full;
  std::unique_ptr<DragCubature> cubature;
  DragPosePairs heldout;
  double training_seconds = 0;
};

const Setup& GetSetup() {
  static const Setup* setup = [] {
    auto* s = new Setup;
    s->swimmer = testing_util::MakeBoxSwimmer({60, 12, 8}, 8, /*ellipsoid=*/true);
    s->full = std::make_unique<FluidDrag>(
        FluidDrag::Create(*s->swimmer.model, s->swimmer.patches.triangles,
                          Eigen::VectorXd::Ones(s->swimmer.patches.num_patches()),
                          FluidDragOptions(), kTimeStep)
            .value());
    DragPosePairOptions pairs;
    pairs.modal_scale = 0.2;
    pairs.modal_rate = 1.0;
    pairs.num_pairs = 800;
    const DragPosePairs training =
        SampleDragPosePairs(s->swimmer.model->layout(), s->swimmer.frequencies, kTimeStep, pairs)
            .value();
    pairs.num_pairs = 50;
    pairs.seed = 2;
    s->heldout =
        SampleDragPosePairs(s->swimmer.model->layout(), s->swimmer.frequencies, kTimeStep, pairs)
            .value();
    CubatureOptions options;
    options.tolerance = 0.03;
    options.method = CubatureMethod::kGreedyNnls;
    const auto start = std::chrono::steady_clock::now();
    StatusOr<DragCubature> cubature = TrainDragCubature(*s->full, training, s->heldout, options);
    s->training_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(cubature.ok()) << cubature.status().message();
    s->cubature = std::make_unique<DragCubature>(std::move(cubature).value());
    return s;
  }();
  return *setup;
}

// Args: 0 = full sum, 1 = cubature; 0 = force only, 1 = force and Jacobians.
void BM_DragEvaluate(benchmark::State& state) {
  const Setup& setup = GetSetup();
  const FluidDrag& drag = state.range(0) == 0 ? *setup.full : setup.cubature->drag;
  const bool jacobians = state.range(1) == 1;
  Eigen::VectorXd q;
  Eigen::MatrixXd d_next, d_now;
  int pair = 0;
  for (auto _ : state) {
    drag.Evaluate(setup.heldout.next.col(pair), setup.heldout.now.col(pair), &q,
                  jacobians ? &d_next : nullptr, jacobians ? &d_now : nullptr);
    benchmark::DoNotOptimize(q.data());
    pair = (pair + 1) % setup.heldout.num_pairs();
  }
  const CubatureResult& result = setup.cubature->result;
  state.SetLabel(std::string(state.range(0) == 0 ? "full" : "cubature") +
                 (jacobians ? " +jacobians" : " force") +
                 " K=" + std::to_string(setup.full->num_patches()) +
                 " V=" + std::to_string(setup.swimmer.model->num_vertices()) +
                 " n=" + std::to_string(setup.swimmer.model->dof()));
  state.counters["patches"] = drag.num_patches();
  state.counters["kept_pct"] = 100.0 * result.fraction;
  state.counters["train_err"] = result.train_error;
  state.counters["heldout_err"] = result.heldout_error;
  state.counters["train_s"] = setup.training_seconds;
}

BENCHMARK(BM_DragEvaluate)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) { return deformplan::testing_util::RunBenchmarkMain(argc, argv); }
