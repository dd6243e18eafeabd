// deformplan_optimize: spacetime optimization of a scene (method.md §5). Loads the scene,
// precomputes its body (or loads --body), runs the hybrid optimizer (or, with --solver=lbfgs,
// the L-BFGS baseline over all variables jointly) with progress on the terminal, and writes
// the trajectory, the controller, the per-iteration log and a summary into --out.
//
// log.csv has one row per outer iteration (hybrid) or per L-BFGS iteration (lbfgs). For lbfgs
// the columns of the hybrid's phases do not apply and are left empty: candidates,
// qcqp_failures, seconds_controller, seconds_forces, seconds_trajectory; seconds_total is the
// iteration's time inside L-BFGS, and contacts_added / contacts_removed are set on the first
// iteration after a contact-set update (which restarts L-BFGS).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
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
#include "core/body/body_file.h"
#include "core/mesh/mesh_import.h"
#include "core/base/output_folder.h"
#include "core/body/precompute.h"
#include "core/scene/scene.h"
#include "core/scene/scene_schema.h"
#include "solvers/controller_replay.h"
#include "solvers/hybrid_optimizer.h"
#include "solvers/initial_guess.h"
#include "solvers/lbfgs_baseline.h"
#include "solvers/plan_metrics.h"
#include "solvers/scene_plan.h"
#include "solvers/trajectory_csv.h"

DEFINE_string(scene, "", "Scene file (JSON); see --helpscene.");
DEFINE_string(out, "", "Output folder (created if missing).");
DEFINE_string(body, "", "Precomputed body file (deformplan_precompute); default: precompute "
                        "the scene's body now.");
DEFINE_bool(helpscene, false, "Print every scene key with its type, default, range and doc.");
DEFINE_string(solver, "", "Override solver.method: hybrid or lbfgs (the L-BFGS baseline).");
DEFINE_int32(outer_iterations, 0, "Override solver.outer_iterations (> 0).");
DEFINE_int32(lm_iterations, 0, "Override solver.lm_iterations (> 0).");
DEFINE_int32(threads, -1, "Override solver.threads (0 = all cores).");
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
DEFINE_int32(lbfgs_iterations, 1000, "--solver=lbfgs: L-BFGS iterations in all (> 0).");
DEFINE_int32(lbfgs_run, 25, "--solver=lbfgs: L-BFGS iterations between contact-set updates, "
                            "each of which restarts L-BFGS (> 0).");

namespace deformplan {
namespace {

int Fail(const std::string& message) {
  std::cerr << "deformplan_optimize: " << message << "\n";
  return 1;
}

// The scene's body settings as precompute options.
PrecomputeOptions PrecomputeOptionsFromScene(const BodySettings& body) {
  PrecomputeOptions options;
  options.import.units.mode = MeshScaleOptions::Mode::kUniformScale;
  options.import.units.uniform_scale = body.scale;
  const TetrahedralizationSettings& tets = body.tetrahedralization;
  options.tetrahedralize.method =
      tets.method == TetrahedralizationMethod::kTetGen ? TetMethod::kTetGen : TetMethod::kVoxel;
  options.tetrahedralize.voxel.resolution = tets.resolution;
  options.tetrahedralize.tetgen.max_radius_edge_ratio = tets.tetgen_quality;
  options.tetrahedralize.tetgen.max_volume = tets.tetgen_max_volume;
  options.material = body.material;
  options.modes.num_modes = body.num_modes;
  options.modal_derivatives = body.modal_derivatives;
  return options;
}

// The body: loaded, or precomputed from the scene (scene.body.size sets the longest side).
StatusOr<Body> ObtainBody(const Scene& scene) {
  if (!FLAGS_body.empty()) return LoadBody(FLAGS_body);
  PrecomputeOptions options = PrecomputeOptionsFromScene(scene.body);
  if (scene.body.size <= 0) return PrecomputeFromFile(scene.body.mesh, options, nullptr);
  options.import.units.mode = MeshScaleOptions::Mode::kKeep;
  StatusOr<ImportedMesh> imported = ImportSurfaceMesh(scene.body.mesh, options.import);
  if (!imported.ok()) return imported.status();
  SurfaceMesh surface = std::move(imported).value().mesh;
  const double longest =
      (surface.vertices.rowwise().maxCoeff() - surface.vertices.rowwise().minCoeff()).maxCoeff();
  if (!(longest > 0)) return Status::Error(scene.body.mesh + ": the mesh has no extent");
  surface.vertices *= scene.body.size / longest;
  StatusOr<Body> body = PrecomputeFromSurface(surface, options, nullptr);
  if (body.ok()) body.value().source_mesh = scene.body.mesh;
  return body;
}

HybridOptions OptionsFromScene(const SolverSettings& solver, const ControllerSettings& controller) {
  HybridOptions options;
  options.controller.multistart.min_frequency = controller.min_frequency;
  options.controller.multistart.frequency_step = controller.frequency_step;
  options.controller.multistart.num_candidates = controller.period_candidates;
  options.outer_iterations = solver.outer_iterations;
  options.lm.max_iterations = solver.lm_iterations;
  options.lm.function_tolerance = solver.function_tolerance;
  options.lm.gradient_tolerance = solver.gradient_tolerance;
  options.lm.num_threads = solver.threads > 0 ? solver.threads : 2;
  options.relative_tolerance = FLAGS_relative_tolerance;
  options.patience = FLAGS_patience;
  if (FLAGS_outer_iterations > 0) options.outer_iterations = FLAGS_outer_iterations;
  if (FLAGS_lm_iterations > 0) options.lm.max_iterations = FLAGS_lm_iterations;
  if (FLAGS_threads >= 0) options.lm.num_threads = FLAGS_threads > 0 ? FLAGS_threads : 2;
  return options;
}

LbfgsBaselineOptions LbfgsOptionsFromScene(const SolverSettings& solver) {
  LbfgsBaselineOptions options;
  options.max_iterations = FLAGS_lbfgs_iterations;
  options.lbfgs.max_iterations = FLAGS_lbfgs_run;
  options.lbfgs.function_tolerance = solver.function_tolerance;
  options.lbfgs.gradient_tolerance = solver.gradient_tolerance;
  options.num_threads = solver.threads > 0 ? solver.threads : 2;
  if (FLAGS_threads >= 0) options.num_threads = FLAGS_threads > 0 ? FLAGS_threads : 2;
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
  if (plan.environment != nullptr) json["longest_flight_frames"] = metrics.longest_flight;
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
  StatusOr<ModelKind> model_kind = ParseModelKind(FLAGS_model);
  if (!model_kind.ok()) return Fail("--model: " + model_kind.status().message());
  StatusOr<Scene> scene = LoadScene(FLAGS_scene);
  if (!scene.ok()) return Fail(scene.status().message());
  SolverMethod method = scene.value().solver.method;
  if (FLAGS_solver == "hybrid") {
    method = SolverMethod::kHybrid;
  } else if (FLAGS_solver == "lbfgs") {
    method = SolverMethod::kLbfgs;
  } else if (!FLAGS_solver.empty()) {
    return Fail("--solver=" + FLAGS_solver + " is not one of: hybrid, lbfgs");
  }
  const bool lbfgs = method == SolverMethod::kLbfgs;
  const HybridOptions options = OptionsFromScene(scene.value().solver, scene.value().controller);
  const LbfgsBaselineOptions lbfgs_options = LbfgsOptionsFromScene(scene.value().solver);
  std::string why;
  if (!(lbfgs ? lbfgs_options.IsValid(&why) : options.IsValid(&why))) return Fail(why);

  std::printf("deformplan_optimize: scene %s\n", FLAGS_scene.c_str());
  StatusOr<Body> body = ObtainBody(scene.value());
  if (!body.ok()) return Fail(body.status().message());
  const SurfaceMeshLoader load = [](const std::string& path) -> StatusOr<SurfaceMesh> {
    StatusOr<ImportedMesh> mesh = ImportSurfaceMesh(path);
    if (!mesh.ok()) return mesh.status();
    return std::move(mesh).value().mesh;
  };
  SceneDragOptions drag_options;
  StatusOr<DragSum> drag_sum = ParseDragSum(FLAGS_drag);
  if (!drag_sum.ok()) return Fail("--drag: " + drag_sum.status().message());
  drag_options.sum = drag_sum.value();
  StatusOr<std::unique_ptr<ScenePlan>> scene_plan =
      BuildScenePlan(scene.value(), body.value(), model_kind.value(), load, drag_options);
  if (!scene_plan.ok()) return Fail(scene_plan.status().message());
  const PlanProblem& plan = scene_plan.value()->plan;
  if (const FluidDrag* drag = scene_plan.value()->drag.get()) {
    std::printf("drag: %d surface patches (%s)", drag->num_patches(), FLAGS_drag.c_str());
    if (const auto& set = scene_plan.value()->drag_cubature)
      std::printf(", %.2f%% of all, training error %.1f%%, held-out error %.1f%%",
                  100 * set->fraction, 100 * set->train_error, 100 * set->heldout_error);
    std::printf("\n");
  }
  std::printf("body: %d vertices, %d tets, %.3f kg, r = %d (%s model), %zu contact candidates, "
              "%zu kinetic vertices; horizon %d frames x %.3f s\n",
              body.value().mesh.num_vertices(), body.value().mesh.num_tets(),
              plan.model->total_mass(), plan.model->num_modes(), FLAGS_model.c_str(),
              plan.contact_candidates.size(), plan.eom.kinetic_vertices.size(), plan.num_frames,
              plan.time_step);

  Trajectory start;
  if (FLAGS_initial_trajectory.empty()) {
    StatusOr<Trajectory> guess = SceneGuess(scene.value().initial, plan);
    if (!guess.ok()) return Fail(FLAGS_scene + ": initial.guess: " + guess.status().message());
    start = std::move(guess).value();
  } else {
    StatusOr<std::string> text = ReadWholeFile(FLAGS_initial_trajectory);
    if (!text.ok()) return Fail("--initial_trajectory: " + text.status().message());
    StatusOr<Trajectory> frames = TrajectoryFromCsv(plan, text.value(), FLAGS_initial_trajectory);
    if (!frames.ok()) return Fail("--initial_trajectory: " + frames.status().message());
    start = std::move(frames).value();
  }
  // The thread count bounds TBB too (the frame cache, contact sets), not only Ceres.
  const tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism,
                                         options.lm.num_threads);
  double elapsed = 0;
  const int total_iterations = lbfgs ? lbfgs_options.max_iterations : options.outer_iterations;
  const auto progress = [&](const OuterIterationLog& entry) {
    PrintProgress(entry, total_iterations, &elapsed);
  };
  RunStatus run_status;
  PlanResult result;  // The shared part of either optimizer's result.
  if (lbfgs) {
    StatusOr<LbfgsBaselineResult> run = RunLbfgsBaseline(plan, lbfgs_options, start, progress);
    if (!run.ok()) return Fail(run.status().message());
    run_status = StatusOf(run.value());
    result = std::move(run).value();
  } else {
    StatusOr<HybridResult> run = RunHybridOptimizer(plan, options, start, progress);
    if (!run.ok()) return Fail(run.status().message());
    run_status = StatusOf(run.value());
    result = std::move(run).value();
  }
  const PlanMetrics metrics = ComputePlanMetrics(plan, result.frames, result.state);
  std::optional<ControllerReplay> replay;
  if (FLAGS_replay) {
    StatusOr<ControllerReplay> run = ReplayController(plan, result.dmp_parameters, result.frames);
    if (!run.ok()) return Fail("--replay: " + run.status().message());
    replay = std::move(run).value();
    std::printf("replay: %s; centre of mass %.4f m from the plan's at the end (max %.4f m), "
                "travel %.4f m (plan %.4f m)\n",
                replay->report.c_str(), replay->final_com_gap, replay->max_com_gap,
                replay->replay_travel, replay->plan_travel);
  }

  const std::string summary = SummaryJson(*scene_plan.value(), body.value(), run_status, result,
                                          metrics, replay ? &*replay : nullptr);
  std::vector<std::pair<std::string, std::string>> files = {
      {FLAGS_out + "/trajectory.csv", TrajectoryToCsv(plan, result.frames, metrics.clearance)},
      {FLAGS_out + "/start.csv", TrajectoryToCsv(plan, start, {})},
      {FLAGS_out + "/controller.json", ControllerJson(plan, result)},
      {FLAGS_out + "/log.csv", LogCsv(result.log, /*phases=*/!lbfgs)},
      {FLAGS_out + "/summary.json", summary},
  };
  if (replay && replay->frames.cols() == plan.num_frames + 1)
    files.push_back({FLAGS_out + "/replay.csv", TrajectoryToCsv(plan, replay->frames, {})});
  const Status written = WriteFilesAtomically(files);
  if (!written.ok()) return Fail(written.message());
  std::printf("%s: %s (%s) after %zu iterations, %.1f s\n%s", FLAGS_out.c_str(),
              run_status.status.c_str(), run_status.solver.c_str(), result.log.size(),
              result.wall_seconds, summary.c_str());
  return run_status.failed ? 2 : 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  gflags::SetUsageMessage("deformplan_optimize --scene=FILE --out=DIR [flags]");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  FLAGS_logtostderr = true;
  google::InitGoogleLogging(argv[0]);
  return deformplan::Run();
}
