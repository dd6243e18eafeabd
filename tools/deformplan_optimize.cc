// deformplan_optimize: spacetime optimization of a scene (docs/method.md §5). Loads the scene,
// precomputes its body (or loads --body), runs the hybrid optimizer (or, with --solver=lbfgs,
// the L-BFGS baseline over all variables jointly) with progress on the terminal, and writes
// the trajectory, the controller, the per-iteration log, a summary and two plots (every cost
// term per iteration, the control force over time) into --out.
//
// log.csv has one row per outer iteration (hybrid) or per L-BFGS iteration (lbfgs). For lbfgs
// the columns of the hybrid's phases do not apply and are left empty: candidates,
// qcqp_failures, seconds_controller, seconds_forces, seconds_trajectory; seconds_total is the
// iteration's time inside L-BFGS, and contacts_added / contacts_removed are set on the first
// iteration after a contact-set update (which restarts L-BFGS).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/output_folder.h"
#include "core/scene/scene.h"
#include "core/scene/scene_schema.h"
#include "solvers/contact_forces_csv.h"
#include "solvers/controller_replay.h"
#include "solvers/hybrid_optimizer.h"
#include "solvers/initial_guess.h"
#include "solvers/lbfgs_baseline.h"
#include "solvers/plan_export.h"
#include "solvers/plan_metrics.h"
#include "solvers/plan_plots.h"
#include "solvers/scene_body.h"
#include "solvers/scene_options.h"
#include "solvers/scene_plan.h"
#include "solvers/trajectory_csv.h"
#include "tools/tool_flags.h"

DEFINE_string(scene, "", "Scene file (JSON); see --helpscene.");
DEFINE_string(out, "", "Output folder (created if missing).");
DEFINE_string(body, "", "Precomputed body file (deformplan_precompute); default: precompute "
                        "the scene's body now.");
DEFINE_bool(helpscene, false, "Print every scene key with its type, default, range and doc.");
// The four flags below override a scene key when given; the schema checks their values.
DEFINE_string(solver, "", "Overrides solver.method: hybrid or lbfgs (the L-BFGS baseline).");
DEFINE_int32(outer_iterations, 0, "Overrides solver.outer_iterations.");
DEFINE_int32(lm_iterations, 0, "Overrides solver.lm_iterations.");
DEFINE_int32(threads, 0, "Overrides solver.threads (0 = all cores).");
DEFINE_string(drag, "cubature",
              "Fluid scenes: the drag sum, cubature (the trained patch subset) or full (every "
              "surface patch, for checking).");
DEFINE_string(model, "rs", "Reduced model: rs (rotation-strain) or linear (linear modal).");
DEFINE_double(relative_tolerance, 1e-4,
              "Stop when the cost falls by less than this fraction over --patience iterations.");
DEFINE_int32(patience, 5, "Outer iterations over which --relative_tolerance is measured.");
DEFINE_string(initial_trajectory, "",
              "Start from this trajectory.csv (an earlier run's, or a hand-made guess) instead of "
              "the scene's initial.guess.");
DEFINE_bool(replay, false,
            "After optimizing, replay the controller open loop (forward simulation from p_0 "
            "driven by the DMP, with the scene's contact or drag) and report in summary.json "
            "how far it stays from the plan; writes replay.csv when every step completes. "
            "Experimental: on the shipped RS scenes the simulator's Newton fails after a few "
            "steps (README).");
DEFINE_string(export, "",
              "After the run, also write these formats into --out (comma-separated: glb, obj, "
              "vtu, report, or all; see deformplan_export). Empty: none.");
DEFINE_int32(lbfgs_iterations, 1000, "--solver=lbfgs: L-BFGS iterations in all (> 0).");
DEFINE_int32(lbfgs_run, 25, "--solver=lbfgs: L-BFGS iterations between contact-set updates, "
                            "each of which restarts L-BFGS (> 0).");

namespace deformplan {
namespace {

int Fail(const std::string& message) {
  std::cerr << "deformplan_optimize: " << message << "\n";
  return 1;
}

// The flags given on the command line that override scene keys. A given flag is never ignored:
// the schema validates its value like the file's, and a rejection names the flag.
std::vector<SceneOverride> FlagOverrides() {
  std::vector<SceneOverride> overrides;
  const auto add = [&](const char* flag, const char* key, const std::string& json_value) {
    if (!gflags::GetCommandLineFlagInfoOrDie(flag).is_default)
      overrides.push_back({key, json_value, std::string("--") + flag});
  };
  add("solver", "solver.method", nlohmann::json(FLAGS_solver).dump());
  add("outer_iterations", "solver.outer_iterations", std::to_string(FLAGS_outer_iterations));
  add("lm_iterations", "solver.lm_iterations", std::to_string(FLAGS_lm_iterations));
  add("threads", "solver.threads", std::to_string(FLAGS_threads));
  return overrides;
}

// The scene's options plus the tool-level knobs that are not scene keys.
HybridOptions HybridOptionsFor(const Scene& scene) {
  HybridOptions options = HybridOptionsFromScene(scene);
  options.relative_tolerance = FLAGS_relative_tolerance;
  options.patience = FLAGS_patience;
  return options;
}

LbfgsBaselineOptions LbfgsOptionsFor(const Scene& scene) {
  LbfgsBaselineOptions options = LbfgsOptionsFromScene(scene);
  options.max_iterations = FLAGS_lbfgs_iterations;
  options.lbfgs.max_iterations = FLAGS_lbfgs_run;
  return options;
}

// How a run ended, as summary.json reports it; the rest of the output is its PlanResult.
struct RunStatus {
  std::string solver;  // "hybrid" or "lbfgs".
  std::string status;
  bool failed = false;
  nlohmann::ordered_json details;  // Solver-specific summary entries.
};

RunStatus StatusOf(const HybridResult& result) {
  RunStatus run;
  run.solver = "hybrid";
  run.status = ToString(result.status);
  run.failed = result.status == HybridStatus::kFailed;
  return run;
}

RunStatus StatusOf(const LbfgsBaselineResult& result) {
  RunStatus run;
  run.solver = "lbfgs";
  run.status = ToString(result.status);
  run.failed = result.status == LbfgsBaselineStatus::kFailed;
  run.details["initial_cost"] = result.initial_cost;
  run.details["evaluations"] = result.evaluations;
  run.details["restarts"] = result.restarts;
  run.details["gradient_max_norm"] = result.gradient_max_norm;
  return run;
}

// `phases`: the hybrid's per-phase columns apply (false for lbfgs: left empty).
std::string LogCsv(const std::vector<OuterIterationLog>& log, bool phases) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "iteration,total";
  for (PlanTerm term : kAllPlanTerms) csv << "," << ToString(term);
  csv << ",dmp_cost,contacts,contacts_added,contacts_removed,self_contacts,candidates,tau,"
         "qcqp_failures,seconds_controller,seconds_forces,seconds_trajectory,seconds_total,"
         "event\n";
  for (const OuterIterationLog& e : log) {
    csv << e.iteration << "," << e.total_cost;
    for (PlanTerm term : kAllPlanTerms) {
      const auto it = e.terms.find(term);
      csv << "," << (it == e.terms.end() ? 0.0 : it->second);
    }
    csv << "," << e.dmp_cost << "," << e.contacts << "," << e.contacts_added << ","
        << e.contacts_removed << "," << e.self_contacts << ",";
    if (phases) csv << e.candidates;
    csv << "," << e.tau << ",";
    if (phases)
      csv << e.qcqp_failures << "," << e.seconds_controller << "," << e.seconds_forces << ","
          << e.seconds_trajectory;
    else
      csv << ",,,";
    csv << "," << e.seconds_total << ",\"" << e.event << "\"\n";
  }
  return csv.str();
}

std::string ControllerJson(const PlanProblem& plan, const PlanResult& result) {
  const Dmp dmp(plan.dmp);
  nlohmann::ordered_json json;
  json["kind"] = dmp.periodic() ? "periodic" : "non_periodic";
  json["num_neurons"] = dmp.num_neurons();
  json["num_outputs"] = dmp.num_outputs();
  json["t_end"] = plan.dmp.t_end;
  json["tau"] = result.tau;
  json["layout"] = "W = [log alpha (N) | mu (N) | beta neuron-major (N r) | log tau (periodic)]";
  json["parameters"] = std::vector<double>(result.dmp_parameters.data(),
                                           result.dmp_parameters.data() + result.dmp_parameters.size());
  return json.dump(2) + "\n";
}

// `replay`: null when --replay=false.
std::string SummaryJson(const ScenePlan& scene_plan, const Body& body, const RunStatus& run,
                        const PlanResult& result, const PlanMetrics& metrics,
                        const ControllerReplay* replay) {
  const PlanProblem& plan = scene_plan.plan;
  nlohmann::ordered_json json;
  json["solver"] = run.solver;
  json["status"] = run.status;
  if (!result.message.empty()) json["message"] = result.message;
  // For the baseline, an "outer iteration" is one L-BFGS iteration (one row of log.csv).
  json["outer_iterations"] = result.log.size();
  json["wall_seconds"] = result.wall_seconds;
  json["frames"] = plan.num_frames;
  json["time_step"] = plan.time_step;
  json["dof_per_frame"] = plan.dof();
  json["vertices"] = body.mesh.num_vertices();
  json["tets"] = body.mesh.num_tets();
  json["model"] = FLAGS_model;
  nlohmann::ordered_json cost;
  cost["total"] = result.log.empty() ? 0.0 : result.log.back().total_cost;
  if (!result.log.empty())
    for (const auto& [term, value] : result.log.back().terms) cost[ToString(term)] = value;
  json["cost"] = cost;
  nlohmann::ordered_json task;
  for (const auto& [name, error] : metrics.task_errors)
    task[name] = {{"value", error.value}, {"unit", error.unit}};
  json["task_error"] = task;
  json["rigid_residual_ratio"] = metrics.rigid_residual_ratio;
  json["max_cone_violation"] = metrics.max_cone_violation;
  json["com_rise"] = metrics.com_rise;
  if (plan.environment != nullptr) {
    json["longest_flight_frames"] = metrics.longest_flight;
    json["max_loaded_contact_distance"] = metrics.max_loaded_contact_distance;
    json["hover_frames"] = metrics.hover_frames;
  }
  json["tau"] = result.tau;
  if (!run.details.empty()) json[run.solver] = run.details;
  if (replay != nullptr) {
    json["replay"] = {{"steps", replay->frames.cols() - 1},
                      {"all_converged", replay->all_converged},
                      {"final_com_gap", replay->final_com_gap},
                      {"max_com_gap", replay->max_com_gap},
                      {"replay_travel", replay->replay_travel},
                      {"plan_travel", replay->plan_travel}};
  }
  return json.dump(2) + "\n";
}

// One progress line per outer iteration, with the estimated time left.
void PrintProgress(const OuterIterationLog& entry, int total_iterations, double* elapsed) {
  *elapsed += entry.seconds_total;
  const double per_iteration = *elapsed / (entry.iteration + 1);
  std::printf("[%3d/%d] cost %.6e", entry.iteration + 1, total_iterations, entry.total_cost);
  for (const auto& [term, value] : entry.terms) std::printf(" %s %.3e", ToString(term), value);
  std::printf(" | contacts %d self %d candidates %d", entry.contacts, entry.self_contacts,
              entry.candidates);
  if (entry.tau > 0) std::printf(" tau %.3f", entry.tau);
  std::printf(" | %.2f s/it, ~%.0f s left %s\n", entry.seconds_total,
              per_iteration * (total_iterations - entry.iteration - 1), entry.event.c_str());
  std::fflush(stdout);
}

// Everything a run works on, loaded and checked before any optimization starts.
struct RunInputs {
  Scene scene;
  bool lbfgs = false;  // The L-BFGS baseline instead of the hybrid optimizer.
  HybridOptions hybrid;
  LbfgsBaselineOptions lbfgs_options;
  Body body;
  std::unique_ptr<ScenePlan> scene_plan;
  Trajectory start;
};

// The starting trajectory: --initial_trajectory, or the scene's initial.guess.
StatusOr<Trajectory> StartTrajectory(const Scene& scene, const PlanProblem& plan) {
  if (FLAGS_initial_trajectory.empty()) {
    StatusOr<Trajectory> guess = SceneGuess(scene.initial, plan);
    if (!guess.ok()) return Status::Error(FLAGS_scene + ": initial.guess: " + guess.status().message());
    return guess;
  }
  StatusOr<std::string> text = ReadWholeFile(FLAGS_initial_trajectory);
  if (!text.ok()) return Status::Error("--initial_trajectory: " + text.status().message());
  StatusOr<Trajectory> frames = TrajectoryFromCsv(plan, text.value(), FLAGS_initial_trajectory);
  if (!frames.ok()) return Status::Error("--initial_trajectory: " + frames.status().message());
  return frames;
}

// Scene, options, body, plan and start, in that order; the first failure ends the run.
StatusOr<std::unique_ptr<RunInputs>> LoadInputs() {
  StatusOr<ModelKind> model_kind = ParseModelKind(FLAGS_model);
  if (!model_kind.ok()) return Status::Error("--model: " + model_kind.status().message());
  StatusOr<Scene> scene = LoadScene(FLAGS_scene, FlagOverrides());
  if (!scene.ok()) return scene.status();
  auto in = std::make_unique<RunInputs>();
  in->scene = std::move(scene).value();
  in->lbfgs = in->scene.solver.method == SolverMethod::kLbfgs;
  in->hybrid = HybridOptionsFor(in->scene);
  in->lbfgs_options = LbfgsOptionsFor(in->scene);
  std::string why;
  if (!(in->lbfgs ? in->lbfgs_options.IsValid(&why) : in->hybrid.IsValid(&why)))
    return Status::Error(why);

  std::printf("deformplan_optimize: scene %s\n", FLAGS_scene.c_str());
  StatusOr<Body> body = ObtainSceneBody(in->scene, FLAGS_body);
  if (!body.ok()) return body.status();
  in->body = std::move(body).value();
  SceneDragOptions drag_options;
  StatusOr<DragSum> drag_sum = ParseDragSum(FLAGS_drag);
  if (!drag_sum.ok()) return Status::Error("--drag: " + drag_sum.status().message());
  drag_options.sum = drag_sum.value();
  StatusOr<std::unique_ptr<ScenePlan>> scene_plan =
      BuildScenePlan(in->scene, in->body, model_kind.value(), ImportObstacleMesh, drag_options);
  if (!scene_plan.ok()) return scene_plan.status();
  in->scene_plan = std::move(scene_plan).value();
  const PlanProblem& plan = in->scene_plan->plan;
  if (const FluidDrag* drag = in->scene_plan->drag.get()) {
    std::printf("drag: %d surface patches (%s)", drag->num_patches(), FLAGS_drag.c_str());
    if (const auto& set = in->scene_plan->drag_cubature)
      std::printf(", %.2f%% of all, training error %.1f%%, held-out error %.1f%%",
                  100 * set->fraction, 100 * set->train_error, 100 * set->heldout_error);
    std::printf("\n");
  }
  std::printf("body: %d vertices, %d tets, %.3f kg, r = %d (%s model), %zu contact candidates, "
              "%zu kinetic vertices; horizon %d frames x %.3f s\n",
              in->body.mesh.num_vertices(), in->body.mesh.num_tets(), plan.model->total_mass(),
              plan.model->num_modes(), FLAGS_model.c_str(), plan.contact_candidates.size(),
              plan.eom.kinetic_vertices.size(), plan.num_frames, plan.time_step);
  StatusOr<Trajectory> start = StartTrajectory(in->scene, plan);
  if (!start.ok()) return start.status();
  in->start = std::move(start).value();
  return in;
}

// Runs the chosen optimizer with one progress line per iteration.
StatusOr<std::pair<RunStatus, PlanResult>> Optimize(const RunInputs& in) {
  const PlanProblem& plan = in.scene_plan->plan;
  const int threads = in.lbfgs ? in.lbfgs_options.num_threads : in.hybrid.lm.num_threads;
  // The thread count bounds TBB too (the frame cache, contact sets), not only Ceres.
  const tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, threads);
  double elapsed = 0;
  const int total = in.lbfgs ? in.lbfgs_options.max_iterations : in.hybrid.outer_iterations;
  const auto progress = [&](const OuterIterationLog& entry) {
    PrintProgress(entry, total, &elapsed);
  };
  if (in.lbfgs) {
    StatusOr<LbfgsBaselineResult> run = RunLbfgsBaseline(plan, in.lbfgs_options, in.start, progress);
    if (!run.ok()) return run.status();
    RunStatus status = StatusOf(run.value());
    return std::make_pair(std::move(status), PlanResult(std::move(run).value()));
  }
  StatusOr<HybridResult> run = RunHybridOptimizer(plan, in.hybrid, in.start, progress);
  if (!run.ok()) return run.status();
  RunStatus status = StatusOf(run.value());
  return std::make_pair(std::move(status), PlanResult(std::move(run).value()));
}

// --replay: the controller driven open loop from p_0, compared with the plan.
StatusOr<ControllerReplay> Replay(const PlanProblem& plan, const PlanResult& result) {
  StatusOr<ControllerReplay> replay = ReplayController(plan, result.dmp_parameters, result.frames);
  if (!replay.ok()) return Status::Error("--replay: " + replay.status().message());
  std::printf("replay: %s; centre of mass %.4f m from the plan's at the end (max %.4f m), "
              "travel %.4f m (plan %.4f m)\n",
              replay.value().report.c_str(), replay.value().final_com_gap,
              replay.value().max_com_gap, replay.value().replay_travel, replay.value().plan_travel);
  return replay;
}

// Every output file, written all together or not at all.
Status WriteOutputs(const RunInputs& in, const RunStatus& run_status, const PlanResult& result,
                    const PlanMetrics& metrics, const ControllerReplay* replay,
                    std::string* summary) {
  const PlanProblem& plan = in.scene_plan->plan;
  *summary = SummaryJson(*in.scene_plan, in.body, run_status, result, metrics, replay);
  std::vector<std::pair<std::string, std::string>> files = {
      {FLAGS_out + "/trajectory.csv", TrajectoryToCsv(plan, result.frames, metrics.clearance)},
      {FLAGS_out + "/start.csv", TrajectoryToCsv(plan, in.start, {})},
      {FLAGS_out + "/controller.json", ControllerJson(plan, result)},
      {FLAGS_out + "/log.csv", LogCsv(result.log, /*phases=*/!in.lbfgs)},
      {FLAGS_out + "/summary.json", *summary},
  };
  if (!plan.contact_candidates.empty() && !result.state.forces.empty())
    files.push_back({FLAGS_out + "/contact_forces.csv",
                     ContactForcesToCsv(plan, result.state.forces)});
  files.push_back({FLAGS_out + "/plot_costs.svg", CostPlotSvg(result.log)});
  if (result.state.dmp_targets.cols() > 0)
    files.push_back({FLAGS_out + "/plot_controls.svg",
                     ControlPlotSvg(result.state.dmp_targets, plan.time_step)});
  if (replay != nullptr && replay->frames.cols() == plan.num_frames + 1)
    files.push_back({FLAGS_out + "/replay.csv", TrajectoryToCsv(plan, replay->frames, {})});
  return WriteFilesAtomically(files);
}

int Run() {
  if (FLAGS_helpscene) {
    std::cout << SceneSchemaHelp();
    return 0;
  }
  if (FLAGS_scene.empty()) return Fail("--scene is required (see --helpscene)");
  if (FLAGS_out.empty()) return Fail("--out is required");
  // Before any work: a run must not end in an output folder it cannot write.
  if (Status folder = CreateOutputFolder(FLAGS_out); !folder.ok())
    return Fail("--out: " + folder.message());
  // --export is checked before the run, not after minutes of optimization.
  std::optional<std::set<ExportFormat>> export_formats;
  if (!FLAGS_export.empty()) {
    StatusOr<std::set<ExportFormat>> parsed = ParseExportFormats(FLAGS_export, "--export");
    if (!parsed.ok()) return Fail(parsed.status().message());
    export_formats = parsed.value();
  }
  StatusOr<std::unique_ptr<RunInputs>> inputs = LoadInputs();
  if (!inputs.ok()) return Fail(inputs.status().message());
  const RunInputs& in = *inputs.value();
  const PlanProblem& plan = in.scene_plan->plan;

  StatusOr<std::pair<RunStatus, PlanResult>> optimized = Optimize(in);
  if (!optimized.ok()) return Fail(optimized.status().message());
  const auto& [run_status, result] = optimized.value();
  const PlanMetrics metrics = ComputePlanMetrics(plan, result.frames, result.state);
  std::optional<ControllerReplay> replay;
  if (FLAGS_replay) {
    StatusOr<ControllerReplay> run = Replay(plan, result);
    if (!run.ok()) return Fail(run.status().message());
    replay = std::move(run).value();
  }

  std::string summary;
  const Status written =
      WriteOutputs(in, run_status, result, metrics, replay ? &*replay : nullptr, &summary);
  if (!written.ok()) return Fail(written.message());
  if (export_formats) {
    PlanExport request;
    request.out = FLAGS_out;
    request.title = FLAGS_scene;
    request.forces = result.state.forces;
    const Status exported =
        ExportPlan(plan, in.body, result.frames, *export_formats, request);
    if (!exported.ok()) return Fail("--export: " + exported.message());
    std::printf("%s: exported --export=%s\n", FLAGS_out.c_str(), FLAGS_export.c_str());
  }
  std::printf("%s: %s (%s) after %zu iterations, %.1f s\n%s", FLAGS_out.c_str(),
              run_status.status.c_str(), run_status.solver.c_str(), result.log.size(),
              result.wall_seconds, summary.c_str());
  return run_status.failed ? 2 : 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "plans a scene by spacetime optimization: deformplan_optimize --scene=FILE --out=DIR "
      "[flags]",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}
