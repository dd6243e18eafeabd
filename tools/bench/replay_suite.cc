#include "tools/bench/replay_suite.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "core/base/binary_io.h"
#include "core/base/stage_timer.h"
#include "core/scene/scene.h"
#include "solvers/controller_json.h"
#include "solvers/controller_replay.h"
#include "solvers/scene_body.h"
#include "solvers/scene_plan.h"

namespace deformplan {
namespace {

namespace fs = std::filesystem;

// Issue 13's real-time goals; the other scenes are timed without one.
const std::map<std::string, double> kRealTimeGoals = {{"swimmer_wave", 100.0},
                                                      {"letter_t_jump", 20.0}};

struct ReplayInput {
  std::string stem;
  std::string controller;  // controller.json path; empty for the passive W = 0
};

// The scenes to time and their controllers (see ReplayBenchOptions::controllers_dir).
StatusOr<std::vector<ReplayInput>> ListInputs(const ReplayBenchOptions& options) {
  std::vector<ReplayInput> inputs;
  if (options.controllers_dir.empty()) {
    for (const auto& [stem, goal] : kRealTimeGoals) inputs.push_back({stem, ""});
    return inputs;
  }
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(options.scenes_dir, error)) {
    if (entry.path().extension() != ".json") continue;
    const std::string stem = entry.path().stem().string();
    const fs::path controller = fs::path(options.controllers_dir) / stem / "controller.json";
    if (fs::is_regular_file(controller, error)) inputs.push_back({stem, controller.string()});
  }
  if (inputs.empty())
    return Status::Error("--controllers=" + options.controllers_dir + ": no <scene>/" +
                         "controller.json for any scene of " + options.scenes_dir);
  std::sort(inputs.begin(), inputs.end(),
            [](const ReplayInput& a, const ReplayInput& b) { return a.stem < b.stem; });
  return inputs;
}

StatusOr<BenchCase> TimeReplay(const ReplayBenchOptions& options, const ReplayInput& input) {
  const std::string scene_path = options.scenes_dir + "/" + input.stem + ".json";
  StatusOr<Scene> scene = LoadScene(scene_path);
  if (!scene.ok()) return scene.status();
  StatusOr<Body> body = ObtainSceneBody(scene.value(), "");
  if (!body.ok()) return body.status();
  StatusOr<std::unique_ptr<ScenePlan>> scene_plan = BuildScenePlan(
      scene.value(), body.value(), ModelKind::kRotationStrain, ImportObstacleMesh);
  if (!scene_plan.ok()) return scene_plan.status();
  const PlanProblem& plan = scene_plan.value()->plan;
  Eigen::VectorXd parameters = Eigen::VectorXd::Zero(Dmp(plan.dmp).num_parameters());
  if (!input.controller.empty()) {
    StatusOr<std::string> text = ReadWholeFile(input.controller);
    if (!text.ok()) return text.status();
    StatusOr<Eigen::VectorXd> read = ControllerFromJson(plan.dmp, text.value(), input.controller);
    if (!read.ok()) return read.status();
    parameters = std::move(read).value();
  }
  const int steps = options.quick ? std::min(4, plan.num_frames) : plan.num_frames;
  const int repetitions = options.quick ? 1 : 3;
  std::vector<double> wall, cpu;
  std::optional<ControllerReplay> last;
  for (int i = 0; i < repetitions; ++i) {
    const StageTimer timer("replay");
    StatusOr<ControllerReplay> replay = ReplayController(plan, parameters, steps, nullptr);
    if (!replay.ok()) return replay.status();
    const StageTiming elapsed = timer.Elapsed();
    wall.push_back(elapsed.wall_seconds);
    cpu.push_back(elapsed.cpu_seconds);
    last = std::move(replay).value();
  }
  const ForwardSimulationResult& simulation = last->simulation;
  double newton = 0, solves = 0, qcqp_solves = 0, converged = 0;
  for (const SimulationStep& step : simulation.steps) {
    newton += step.newton_iterations;
    solves += step.contact_solves;
    qcqp_solves += step.qcqp_solves;
    converged += step.status == StepStatus::kConverged ||
                 step.status == StepStatus::kConvergedWithSubsteps;
  }
  const double completed = static_cast<double>(last->frames.cols() - 1);
  BenchCase c;
  c.suite = "replay";
  c.name = input.stem;
  c.setup = std::to_string(steps) + " steps of " + std::to_string(plan.time_step) +
            " s, RS model, one thread, median of " + std::to_string(repetitions) + "; " +
            (input.controller.empty() ? "passive controller W = 0 (no --controllers)"
                                      : "controller " + input.controller);
  BenchVariant variant;
  variant.name = "replay";
  variant.median_seconds = Median(wall);
  const double per_step = std::max(1.0, static_cast<double>(simulation.steps.size()));
  variant.figures = {{"steps", completed},
                     {"converged_steps", converged},
                     {"cpu_seconds", Median(cpu)},
                     {"steps_per_second", completed / variant.median_seconds},
                     {"newton_iterations_per_step", newton / per_step},
                     {"contact_solves_per_step", solves / per_step},
                     {"qcqp_solves_per_step", qcqp_solves / per_step}};
  c.variants.push_back(variant);
  const auto goal = kRealTimeGoals.find(input.stem);
  c.ratios.push_back({"real-time factor (simulated / wall s)",
                      completed * plan.time_step / variant.median_seconds,
                      goal != kRealTimeGoals.end() ? std::optional<double>(goal->second)
                                                   : std::nullopt,
                      false});
  return c;
}

}  // namespace

StatusOr<std::vector<BenchCase>> RunReplaySuite(const ReplayBenchOptions& options) {
  StatusOr<std::vector<ReplayInput>> inputs = ListInputs(options);
  if (!inputs.ok()) return inputs.status();
  std::vector<BenchCase> cases;
  for (const ReplayInput& input : inputs.value()) {
    StatusOr<BenchCase> c = TimeReplay(options, input);
    if (!c.ok()) return Status::Error(input.stem + ": " + c.status().message());
    cases.push_back(std::move(c).value());
  }
  return cases;
}

}  // namespace deformplan
