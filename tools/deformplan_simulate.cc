// deformplan_simulate: drives a scene's body with a planned controller alone, q(t) = D(t; W),
// from p_0 at rest (docs/method.md §4), in the forward simulator of solvers/forward_simulator.h
// (the code of deformplan_optimize --replay), and writes trajectory.csv in the plan's format
// plus summary.json (solvers/replay_summary.h) into --out, atomically.

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/output_folder.h"
#include "core/scene/scene.h"
#include "solvers/controller_json.h"
#include "solvers/controller_replay.h"
#include "solvers/plan_metrics.h"
#include "solvers/replay_summary.h"
#include "solvers/trajectory_csv.h"
#include "tools/scene_flags.h"
#include "tools/tool_flags.h"

DEFINE_string(scene, "", "Scene file (JSON) the controller was planned for.");
DEFINE_string(controller, "", "controller.json written by deformplan_optimize for --scene.");
DEFINE_string(out, "", "Output folder (created if missing).");
DEFINE_double(duration, 0,
              "Simulated time, s (rounded to whole time steps); 0: the scene's horizon. A "
              "periodic controller may run longer than the plan.");
DEFINE_string(plan, "",
              "The plan's trajectory.csv: summary.json then compares the replay with it (centre "
              "of mass gap per frame, its maximum, the travel ratio).");
DEFINE_int32(contact_dual_iterations, 0,
             "Newton steps of the contact problem's dual before the interior-point QCQP takes "
             "over (solvers/contact_dual_newton.h); 0: the QCQP alone (default).");

namespace deformplan {
namespace {

// The number of steps --duration asks for (the horizon when 0).
StatusOr<int> NumSteps(const PlanProblem& plan) {
  if (FLAGS_duration == 0) return plan.num_frames;
  const double steps = std::round(FLAGS_duration / plan.time_step);
  if (!(FLAGS_duration > 0) || !(steps >= 1) || steps > 1e7)
    return Status::Error("--duration=" + std::to_string(FLAGS_duration) +
                         ": expected 0 (the horizon) or a positive time of at most 1e7 steps "
                         "of " + std::to_string(plan.time_step) + " s");
  return static_cast<int>(steps);
}

int Run() {
  if (FLAGS_scene.empty()) return Fail("--scene is required");
  if (FLAGS_controller.empty()) return Fail("--controller is required");
  if (FLAGS_out.empty()) return Fail("--out is required");
  if (Status folder = CreateOutputFolder(FLAGS_out); !folder.ok())
    return Fail("--out: " + folder.message());
  StatusOr<std::string> controller_text = ReadWholeFile(FLAGS_controller);
  if (!controller_text.ok()) return Fail("--controller: " + controller_text.status().message());
  std::optional<std::string> plan_text;
  if (!FLAGS_plan.empty()) {
    StatusOr<std::string> text = ReadWholeFile(FLAGS_plan);
    if (!text.ok()) return Fail("--plan: " + text.status().message());
    plan_text = std::move(text).value();
  }
  StatusOr<Scene> scene = LoadScene(FLAGS_scene);
  if (!scene.ok()) return Fail(scene.status().message());
  StatusOr<std::unique_ptr<ScenePlanInputs>> loaded = LoadScenePlanFromFlags(scene.value());
  if (!loaded.ok()) return Fail(loaded.status().message());
  PrintScenePlan(*loaded.value());
  const PlanProblem& plan = loaded.value()->scene_plan->plan;
  StatusOr<int> steps = NumSteps(plan);
  if (!steps.ok()) return Fail(steps.status().message());
  StatusOr<Eigen::VectorXd> parameters =
      ControllerFromJson(plan.dmp, controller_text.value(), FLAGS_controller);
  if (!parameters.ok()) return Fail("--controller: " + parameters.status().message());
  std::optional<Trajectory> planned;
  if (plan_text) {
    StatusOr<Trajectory> frames = TrajectoryFromCsv(plan, *plan_text, FLAGS_plan);
    if (!frames.ok()) return Fail("--plan: " + frames.status().message());
    planned = std::move(frames).value();
  }

  ForwardSimulationOptions options = SimulationOptionsFor(plan);
  options.contact_dual_iterations = FLAGS_contact_dual_iterations;
  StatusOr<ControllerReplay> replay = ReplayController(
      plan, parameters.value(), steps.value(), planned ? &*planned : nullptr, &options);
  if (!replay.ok()) return Fail(replay.status().message());
  nlohmann::ordered_json summary;
  summary["scene"] = FLAGS_scene;
  summary["controller"] = FLAGS_controller;
  summary["time_step"] = plan.time_step;
  summary["duration"] = steps.value() * plan.time_step;
  summary.update(ReplaySummary(replay.value(), plan.time_step, plan.environment != nullptr));
  const std::string summary_text = summary.dump(2) + "\n";
  const Status written = WriteFilesAtomically(
      {{FLAGS_out + "/trajectory.csv",
        TrajectoryToCsv(plan, replay.value().frames, replay.value().flight.clearance)},
       {FLAGS_out + "/summary.json", summary_text}});
  if (!written.ok()) return Fail(written.message());
  std::printf("%s\n%s: wrote trajectory.csv and summary.json\n",
              replay.value().simulation.BriefReport().c_str(), FLAGS_out.c_str());
  // A diverged step ends the simulation early: the outputs are written, the run failed.
  return replay.value().frames.cols() == steps.value() + 1 ? 0 : 2;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "drives a scene's body with a planned controller alone: deformplan_simulate "
      "--scene=FILE --controller=controller.json --out=DIR [--duration=s] "
      "[--plan=trajectory.csv]",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}
