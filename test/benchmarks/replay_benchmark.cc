// Steps per second of the open-loop replay (solvers/controller_replay.h, the code of
// deformplan_simulate) on the shipped scenes: scenes/letter_t_jump_ballistic.json (ground contact,
// planar), scenes/swimmer.json and scenes/fish_swim.json (drag cubature). Each scene's body
// is precomputed once at start-up as deformplan_simulate does (RS model, drag cubature); one
// benchmark iteration replays the scene's whole horizon, single-threaded.
//
// The controller of scene S is read from $DEFORMPLAN_CONTROLLERS/S/controller.json (e.g. the
// deformplan_optimize runs in /work/runs, one folder per scene stem); a scene without one is
// skipped with an error that names the missing file, so no figure comes from a stand-in.
//
// Run: DEFORMPLAN_CONTROLLERS=/work/runs ./build/test/benchmarks/deformplan_replay_benchmark
#include <benchmark/benchmark.h>
#include <glog/logging.h>
#include <tbb/global_control.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "core/base/binary_io.h"
#include "core/scene/scene.h"
#include "solvers/controller_json.h"
#include "solvers/controller_replay.h"
#include "solvers/scene_body.h"
#include "solvers/scene_plan.h"
#include "test/testing/benchmark_main.h"

namespace deformplan {
namespace {

const char* const kScenes[] = {"letter_t_jump_ballistic", "swimmer", "fish_swim"};

void BM_Replay(benchmark::State& state) {
  const std::string name = kScenes[state.range(0)];
  state.SetLabel(name);
  const char* folder = std::getenv("DEFORMPLAN_CONTROLLERS");
  const std::string controller_path =
      std::string(folder ? folder : "$DEFORMPLAN_CONTROLLERS") + "/" + name + "/controller.json";
  StatusOr<std::string> controller_text = ReadWholeFile(controller_path);
  if (!controller_text.ok()) {
    state.SkipWithError(("no controller: " + controller_text.status().message()).c_str());
    return;
  }
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  StatusOr<Scene> scene =
      LoadScene(std::string(DEFORMPLAN_SOURCE_DIR) + "/scenes/" + name + ".json");
  CHECK(scene.ok()) << scene.status().message();
  StatusOr<Body> body = ObtainSceneBody(scene.value(), "");
  CHECK(body.ok()) << body.status().message();
  StatusOr<std::unique_ptr<ScenePlan>> scene_plan = BuildScenePlan(
      scene.value(), body.value(), ModelKind::kRotationStrain, ImportObstacleMesh);
  CHECK(scene_plan.ok()) << scene_plan.status().message();
  const PlanProblem& plan = scene_plan.value()->plan;
  StatusOr<Eigen::VectorXd> parameters =
      ControllerFromJson(plan.dmp, controller_text.value(), controller_path);
  if (!parameters.ok()) {
    state.SkipWithError(parameters.status().message().c_str());
    return;
  }
  int converged = 0, steps = 0;
  for (auto _ : state) {
    StatusOr<ControllerReplay> replay =
        ReplayController(plan, parameters.value(), plan.num_frames, nullptr);
    CHECK(replay.ok()) << replay.status().message();
    steps = static_cast<int>(replay.value().frames.cols()) - 1;
    converged = 0;
    for (const SimulationStep& step : replay.value().simulation.steps)
      converged += step.status == StepStatus::kConverged ||
                   step.status == StepStatus::kConvergedWithSubsteps;
  }
  state.counters["steps_per_second"] =
      benchmark::Counter(plan.num_frames, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["real_time_factor"] = benchmark::Counter(
      plan.num_frames * plan.time_step, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps"] = steps;
  state.counters["converged"] = converged;
}

// A fixed iteration count: the set-up (a precompute) runs once per benchmark call.
BENCHMARK(BM_Replay)->DenseRange(0, 2)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  return deformplan::testing_util::RunBenchmarkMain(argc, argv, [] {
    benchmark::AddCustomContext("setup",
                                "shipped scenes, RS model, drag cubature, one thread; one "
                                "iteration = the plan's whole horizon");
  });
}
