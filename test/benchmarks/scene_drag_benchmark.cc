// Why the swimmer's drag cubature keeps about 200 patches: its size against the training
// tolerance and against the motions it is trained on, on a shipped scene
// (scenes/swimmer_wave.json, its body precomputed at start-up, RS model, 652 surface patches).
// Training as BuildSceneDrag does (greedy NNLS on the balanced u, c, w rows, 400 sampled steps,
// 50 held-out), but with the sampled motions restricted per variant. Counters: `kept`, the
// balanced held-out error `heldout` (what deformplan_optimize prints) and its u, c, w blocks
// (unbalanced), and `wave`, the balanced error on the 100 steps of the scene's wave start
// (solvers/wave_guess.h, solved with the full sum): a trajectory of the kind a plan swims,
// which no variant trains on.
//
// Run: ./build/test/benchmarks/deformplan_scene_drag_benchmark
#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/body/body_cubature.h"
#include "core/cubature/drag_cubature.h"
#include "core/scene/scene.h"
#include "solvers/initial_guess.h"
#include "solvers/plan_problem.h"
#include "solvers/scene_body.h"
#include "solvers/scene_drag.h"
#include "solvers/scene_plan.h"
#include "test/testing/benchmark_main.h"
#include "test/testing/row_block_samples.h"

namespace deformplan {
namespace {

struct Setup {
  Scene scene;
  Body body;
  std::unique_ptr<ScenePlan> scene_plan;  // Full drag sum.
  DragPosePairs wave_steps;
};

const Setup& GetSetup() {
  static const Setup* setup = [] {
    auto* s = new Setup;
    StatusOr<Scene> scene =
        LoadScene(std::string(DEFORMPLAN_SOURCE_DIR) + "/scenes/swimmer_wave.json");
    CHECK(scene.ok()) << scene.status().message();
    s->scene = std::move(scene).value();
    StatusOr<Body> body = ObtainSceneBody(s->scene, "");
    CHECK(body.ok()) << body.status().message();
    s->body = std::move(body).value();
    SceneDragOptions full;
    full.sum = DragSum::kFull;
    StatusOr<std::unique_ptr<ScenePlan>> plan = BuildScenePlan(
        s->scene, s->body, ModelKind::kRotationStrain, ImportObstacleMesh, full);
    CHECK(plan.ok()) << plan.status().message();
    s->scene_plan = std::move(plan).value();
    // Which modes bend out of the plane (z): the voxel body's modes mix y and z.
    for (int k = 0; k < s->body.modes.cols(); ++k) {
      const Eigen::VectorXd mode = s->body.modes.col(k);
      double share[3] = {0, 0, 0};
      for (int j = 0; j < mode.size(); ++j) share[j % 3] += mode(j) * mode(j);
      const double total = share[0] + share[1] + share[2];
      std::printf("mode %d: %.3g rad/s, displacement share x %.2f y %.2f z %.2f\n", k,
                  std::sqrt(s->body.eigenvalues(k)), share[0] / total, share[1] / total,
                  share[2] / total);
    }
    StatusOr<Trajectory> frames = SceneGuess(s->scene.initial, s->scene_plan->plan);
    CHECK(frames.ok()) << frames.status().message();
    const int steps = static_cast<int>(frames.value().cols()) - 1;
    s->wave_steps.now = frames.value().leftCols(steps);
    s->wave_steps.next = frames.value().rightCols(steps);
    return s;
  }();
  return *setup;
}

using testing_util::RowBlockSamples;

// The motions sampled (range(1)).
enum Motion {
  kEveryMotion = 0,     // SampleDragPosePairs as BuildSceneDrag calls it.
  kRigidOnly = 1,       // Rigid velocities only (modal rates ~0), shapes and rotations random.
  kModalOnly = 2,       // Modal rates only (no rigid velocity).
  kRestTranslation = 3, // The rest shape, unrotated, translating (3D velocities).
  kPlanar = 4,          // Every motion, with the out-of-plane coordinates held at 0.
  kPlanarRestTranslation = 5,  // The rest shape translating in the plane; in-plane rigid rows.
};

// range(0): training tolerance in ‰; range(1): Motion.
void BM_SwimmerDrag(benchmark::State& state) {
  const Setup& setup = GetSetup();
  const FluidDrag& full = *setup.scene_plan->drag;
  const PlanProblem& plan = setup.scene_plan->plan;
  const FrameLayout layout = plan.model->layout();
  const auto motion = static_cast<Motion>(state.range(1));
  SceneDragOptions options;
  options.trainer.tolerance = 1e-3 * static_cast<double>(state.range(0));
  const Eigen::VectorXd frequencies = setup.body.eigenvalues.cwiseSqrt();
  DragPosePairOptions pairs;
  pairs.modal_scale =
      TrainingModalScale(setup.body.mesh.rest, setup.body.modes, options.pose_amplitude);
  pairs.modal_rate = pairs.modal_scale * frequencies.minCoeff();
  pairs.num_pairs = options.training_pairs;
  pairs.seed = options.seed;
  constexpr double kTiny = 1e-9;  // The sampler's scales must be positive.
  if (motion == kRigidOnly) pairs.modal_rate *= kTiny;
  if (motion == kModalOnly) pairs.linear_speed = pairs.angular_speed = 0;
  if (motion == kRestTranslation || motion == kPlanarRestTranslation) {
    pairs.modal_scale *= kTiny;
    pairs.modal_rate *= kTiny;
    pairs.rotation = pairs.angular_speed = 0;
  }
  DragPosePairs training =
      SampleDragPosePairs(layout, frequencies, plan.time_step, pairs).value();
  pairs.num_pairs = options.heldout_pairs;
  pairs.seed = options.seed + 1;
  DragPosePairs heldout = SampleDragPosePairs(layout, frequencies, plan.time_step, pairs).value();
  const std::vector<int> out_of_plane = OutOfPlaneCoordinates(layout, *plan.planar_normal);
  if (motion == kPlanar || motion == kPlanarRestTranslation) {
    for (DragPosePairs* set : {&training, &heldout})
      for (const int k : out_of_plane) set->now.row(k).setZero(), set->next.row(k).setZero();
  }
  const DragCubatureSamples training_samples(full, training), heldout_samples(full, heldout),
      wave(full, setup.wave_steps);
  const Eigen::VectorXd scales =
      BalancedRowScales(training_samples, FrameRowBlocks(layout.r)).value();
  Eigen::VectorXd fitted = scales;  // The rows trained on.
  if (motion == kPlanarRestTranslation) {
    fitted.head(layout.r).setZero();
    for (const int k : out_of_plane) fitted(k) = 0;
  }
  const RowScaledSamples fit_training(training_samples, fitted),
      fit_heldout(heldout_samples, fitted), scaled_wave(wave, fitted);
  for (auto _ : state) {
    StatusOr<CubatureResult> trained = TrainCubature(fit_training, &fit_heldout, options.trainer);
    CHECK(trained.ok()) << trained.status().message();
    const CubatureResult& result = trained.value();
    const auto error = [&](const CubatureSamples& samples) {
      return CubatureRelativeError(samples, result.indices, result.weights).value();
    };
    state.counters["kept"] = static_cast<double>(result.indices.size());
    state.counters["kept_pct"] = 100.0 * result.fraction;
    state.counters["vertices"] = [&] {
      std::vector<int> corners;
      for (const int k : result.indices)
        for (int a = 0; a < 3; ++a) corners.push_back(full.triangles()(a, k));
      std::sort(corners.begin(), corners.end());
      return static_cast<double>(std::unique(corners.begin(), corners.end()) - corners.begin());
    }();
    state.counters["train"] = result.train_error;
    state.counters["heldout"] = result.heldout_error;
    if (motion != kPlanarRestTranslation) {
      state.counters["heldout_u"] = error(RowBlockSamples(heldout_samples, 0, layout.r));
      state.counters["heldout_c"] = error(RowBlockSamples(heldout_samples, layout.c(), 3));
      state.counters["heldout_w"] = error(RowBlockSamples(heldout_samples, layout.w(), 3));
    }
    state.counters["wave"] = error(scaled_wave);
  }
  state.SetLabel(std::to_string(full.num_patches()) + " patches, motion " +
                 std::to_string(state.range(1)));
}
BENCHMARK(BM_SwimmerDrag)
    ->ArgNames({"tol", "motion"})
    ->ArgsProduct({{30, 50, 80, 100, 150, 200}, {kEveryMotion}})
    ->ArgsProduct({{30}, {kRigidOnly, kModalOnly, kRestTranslation, kPlanar,
                          kPlanarRestTranslation}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) { return deformplan::testing_util::RunBenchmarkMain(argc, argv); }
