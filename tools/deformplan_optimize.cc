// deformplan_optimize: spacetime optimization of a scene (docs/method.md §5). Loads the scene,
// precomputes its body (or loads --body), runs the hybrid optimizer (or, with --solver=lbfgs,
// the L-BFGS baseline over all variables jointly) with progress on the terminal, and writes
// the trajectory, the controller, the per-iteration log, a summary and two plots (every cost
// term per iteration, the control force over time) into --out. The hybrid run with one start
// checkpoints into --out every --checkpoint_every iterations and on SIGINT/SIGTERM, and
// --resume continues from there (tools/checkpoint_flags.h).
//
// log.csv's columns: solvers/optimization_log_csv.h. For lbfgs, seconds_total is the
// iteration's time inside L-BFGS, and contacts_added / contacts_removed are set on the first
// iteration after a contact-set update (which restarts L-BFGS).

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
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
#include "core/body/body_file.h"
#include "core/scene/finite_json.h"
#include "core/scene/scene.h"
#include "core/scene/scene_schema.h"
#include "solvers/airborne_frames.h"
#include "solvers/contact_clusters_json.h"
#include "solvers/contact_forces_csv.h"
#include "solvers/controller_json.h"
#include "solvers/controller_replay.h"
#include "solvers/hybrid_optimizer.h"
#include "solvers/initial_guess.h"
#include "solvers/lbfgs_baseline.h"
#include "solvers/optimization_log_csv.h"
#include "solvers/plan_export.h"
#include "solvers/plan_memory.h"
#include "solvers/plan_metrics.h"
#include "solvers/plan_plots.h"
#include "solvers/replay_summary.h"
#include "solvers/scene_body.h"
#include "solvers/scene_options.h"
#include "solvers/scene_plan.h"
#include "solvers/task_verdict.h"
#include "solvers/trajectory_csv.h"
#include "tools/checkpoint_flags.h"
#include "tools/memory_flags.h"
#include "tools/scene_body_flags.h"
#include "tools/scene_flags.h"
#include "tools/stop_signals.h"
#include "tools/tool_flags.h"

DEFINE_string(scene, "", "Scene file (JSON); see --helpscene.");
DEFINE_string(out, "", "Output folder (created if missing).");
DEFINE_bool(helpscene, false, "Print every scene key with its type, default, range and doc.");
// The six flags below override a scene key when given; the schema checks their values.
DEFINE_string(solver, "", "Overrides solver.method: hybrid or lbfgs (the L-BFGS baseline).");
DEFINE_int32(outer_iterations, 0, "Overrides solver.outer_iterations.");
DEFINE_int32(lm_iterations, 0, "Overrides solver.lm_iterations.");
DEFINE_int32(threads, 0, "Overrides solver.threads (0 = all cores).");
DEFINE_int32(seed, 0, "Overrides initial.seed (the random start and the DMP's initial alpha, "
                      "beta).");
DEFINE_int32(starts, 0, "Overrides solver.starts (the seeded multi-start's number of runs).");
DEFINE_double(relative_tolerance, 1e-4,
              "Stop (converged) when the cost fell, by less than this fraction, over --patience "
              "iterations; a rise is not convergence.");
DEFINE_int32(patience, 5, "Outer iterations over which --relative_tolerance is measured.");
DEFINE_string(initial_trajectory, "",
              "Start from this trajectory.csv (an earlier run's, or a hand-made guess) instead of "
              "the scene's initial.guess.");
DEFINE_bool(replay, true,
            "After optimizing, replay the controller open loop (forward simulation from p_0 "
            "driven by the DMP, with the scene's contact or drag; the code of "
            "deformplan_simulate), report in summary.json how far it stays from the plan and "
            "write replay.csv.");
DEFINE_string(export, "",
              "After the run, also write these formats into --out (comma-separated: glb, obj, "
              "vtu, report, or all; see deformplan_export). Empty: none.");
DEFINE_int32(lbfgs_iterations, 1000, "--solver=lbfgs: L-BFGS iterations in all (> 0).");
DEFINE_int32(lbfgs_run, 25, "--solver=lbfgs: L-BFGS iterations between contact-set updates, "
                            "each of which restarts L-BFGS (> 0).");

namespace deformplan {
namespace {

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
  add("seed", "initial.seed", std::to_string(FLAGS_seed));
  add("starts", "solver.starts", std::to_string(FLAGS_starts));
  return overrides;
}

// The scene's options plus the tool-level knobs that are not scene keys.
HybridOptions HybridOptionsFor(const Scene& scene) {
  HybridOptions options = HybridOptionsFromScene(scene);
  options.relative_tolerance = FLAGS_relative_tolerance;
  options.patience = FLAGS_patience;
  // On SIGINT or SIGTERM (a study's deadline, Slurm's time limit) the hybrid optimizer stops
  // after the outer iteration in flight, writes its checkpoint, and the outputs are written
  // with the state so far, status "interrupted".
  options.stop_requested = StopSignalReceived;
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
  bool interrupted = false;  // By SIGINT or SIGTERM, before its stopping rule.
  nlohmann::ordered_json details;  // Solver-specific summary entries.
};

RunStatus StatusOf(const HybridResult& result) {
  RunStatus run;
  run.solver = "hybrid";
  run.status = ToString(result.status);
  run.failed = result.status == HybridStatus::kFailed ||
               result.status == HybridStatus::kNumericalError;
  run.interrupted = result.status == HybridStatus::kInterrupted;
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

// `replay`: null when --replay=false.
nlohmann::ordered_json SummaryJson(const Scene& scene, const ScenePlan& scene_plan,
                                   const Body& body, const RunStatus& run,
                                   const PlanResult& result,
                                   const PlanMetrics& metrics, const ControllerReplay* replay,
                                   const Trajectory& start,
                                   const std::map<std::string, TaskTermVerdict>& verdicts) {
  const PlanProblem& plan = scene_plan.plan;
  nlohmann::ordered_json json;
  // Which run this is, so that a summary read on its own names its scene and seed.
  json["scene"] = FLAGS_scene;
  json["seed"] = scene.initial.seed;
  json["solver"] = run.solver;
  json["status"] = JudgedStatus(run.status, AllMet(verdicts));
  if (!result.message.empty()) json["message"] = result.message;
  // For the baseline, an "outer iteration" is one L-BFGS iteration (one row of log.csv).
  json["outer_iterations"] = result.log.size();
  json["wall_seconds"] = result.wall_seconds;
  json["frames"] = plan.num_frames;
  json["time_step"] = plan.time_step;
  json["dof_per_frame"] = plan.dof();
  json["vertices"] = body.mesh.num_vertices();
  json["tets"] = body.mesh.num_tets();
  json["model"] = ModelFlag();
  nlohmann::ordered_json cost;
  cost["total"] = result.log.empty() ? 0.0 : result.log.back().total_cost;
  if (!result.log.empty())
    for (const auto& [term, value] : result.log.back().terms) cost[ToString(term)] = value;
  json["cost"] = cost;
  nlohmann::ordered_json task;
  for (const auto& [name, verdict] : verdicts)
    task[name] = {{"value", verdict.error.value}, {"unit", verdict.error.unit},
                  {"asked", verdict.asked}, {"reference", verdict.reference},
                  {"relative", verdict.relative},
                  {"met", verdict.met}};
  json["task_error"] = task;
  json["task_tolerance"] = plan.task.tolerance;
  json["task_met"] = AllMet(verdicts);
  // Attribution: how far the start alone travels next to the plan (a wave start swims).
  json["travel"] = Travel(plan, result.frames);
  json["start_travel"] = Travel(plan, start);
  json["rigid_residual_ratio"] = metrics.rigid_residual_ratio;
  json["max_cone_violation"] = metrics.max_cone_violation;
  json["com_rise"] = metrics.com_rise;
  // Attribution of a rise, as start_travel is of a travel: a start that already jumps.
  json["start_com_rise"] = ComputeFlightMetrics(plan, start).com_rise;
  if (plan.environment != nullptr) {
    json["longest_flight_frames"] = metrics.longest_flight;
    json["airborne_frames"] = LongestAirborneRun(metrics.clearance);
    // The deepest a contact candidate goes into the world (negative: penetration), which
    // max_loaded_contact_distance, measured from above, does not see.
    json["min_world_clearance"] =
        *std::min_element(metrics.clearance.begin(), metrics.clearance.end());
    json["max_loaded_contact_distance"] = metrics.max_loaded_contact_distance;
    json["hover_frames"] = metrics.hover_frames;
    // Where the distance above comes from (null: the frame has no loaded contact).
    nlohmann::ordered_json by_frame = nlohmann::ordered_json::array();
    for (double d : metrics.loaded_contact_distance_by_frame)
      by_frame.push_back(std::isnan(d) ? nlohmann::ordered_json() : nlohmann::ordered_json(d));
    json["loaded_contact_distance_by_frame"] = by_frame;
    json["slip_travel"] = metrics.slip.slip_travel;
    json["com_path"] = metrics.slip.com_path;
    if (metrics.slip.slip_ratio) json["slip_ratio"] = *metrics.slip.slip_ratio;
    json["contact_clusters"] = ContactClustersJson(ComputeContactClusters(plan, result.state));
  }
  json["rotation_swept"] = metrics.rotation_swept;
  if (metrics.min_obstacle_clearance)
    json["min_obstacle_clearance"] = *metrics.min_obstacle_clearance;
  json["tau"] = result.tau;
  if (!run.details.empty()) json[run.solver] = run.details;
  if (replay != nullptr)
    json["replay"] = ReplaySummary(*replay, plan.time_step, plan.environment != nullptr);
  return json;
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
  SeededMultiStartOptions multistart;
  LbfgsBaselineOptions lbfgs_options;
  std::unique_ptr<ScenePlanInputs> loaded;  // The body and the plan.
  const ScenePlan* scene_plan = nullptr;     // loaded->scene_plan.
  Trajectory start;
  // Hybrid with one start: checkpoints to checkpoint_path (--checkpoint_every, SIGINT/SIGTERM).
  bool checkpointed = false;
  std::string checkpoint_path;
  CheckpointProvenance provenance;
  std::optional<HybridCheckpoint> resumed;  // --resume: the state the run continues from.
};

// What must be equal for a resumed run to repeat the iterations of the one that checkpointed:
// the resolved scene (threads and seed included), the body, the start (the scene's guess or
// --initial_trajectory) and the flags that change the result but are not scene keys.
CheckpointProvenance ProvenanceOf(const RunInputs& in) {
  CheckpointProvenance provenance;
  provenance.scene = SceneToJson(in.scene);
  const std::string body = SerializeBody(in.loaded->body);
  provenance.body_hash = Fnv1a64(body.data(), body.size());
  const uint64_t start = Fnv1a64(reinterpret_cast<const char*>(in.start.data()),
                                 sizeof(double) * static_cast<size_t>(in.start.size()));
  char settings[256];
  std::snprintf(settings, sizeof settings,
                "model=%s; relative_tolerance=%.17g; patience=%d; start=%016llx",
                ModelFlag().c_str(), FLAGS_relative_tolerance, FLAGS_patience,
                static_cast<unsigned long long>(start));
  provenance.settings = settings;
  return provenance;
}

// --checkpoint_every and --resume for a hybrid run with one start; the others refuse --resume.
Status SetUpCheckpoints(RunInputs* inputs) {
  RunInputs& in = *inputs;
  if (in.lbfgs || in.multistart.starts > 1) {
    if (ResumeFromFlags())
      return Status::Error(std::string("--resume: ") +
                           (in.lbfgs ? "--solver=lbfgs" : "solver.starts > 1") +
                           " runs are not checkpointed, so they cannot resume");
    return Status::Ok();
  }
  in.checkpointed = true;
  in.checkpoint_path = CheckpointPath(FLAGS_out);
  in.provenance = ProvenanceOf(in);
  if (ResumeFromFlags()) {
    StatusOr<HybridCheckpoint> checkpoint =
        ReadCheckpointToResume(in.checkpoint_path, in.provenance);
    if (!checkpoint.ok()) return checkpoint.status();
    in.resumed = std::move(checkpoint).value();
    in.hybrid.resume = &*in.resumed;
    std::printf("resuming %s after outer iteration %d\n", in.checkpoint_path.c_str(),
                in.resumed->next_iteration);
  }
  in.hybrid.checkpoint_every = CheckpointEveryFromFlags();
  // The callback captures copies, not `in`: RunInputs lives as long as the run anyway.
  in.hybrid.checkpoint = [path = in.checkpoint_path,
                          provenance = in.provenance](const HybridCheckpoint& checkpoint) {
    return WriteCheckpoint(path, provenance, checkpoint);
  };
  return Status::Ok();
}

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
  StatusOr<Scene> scene = LoadScene(FLAGS_scene, FlagOverrides());
  if (!scene.ok()) return scene.status();
  auto in = std::make_unique<RunInputs>();
  in->scene = std::move(scene).value();
  in->lbfgs = in->scene.solver.method == SolverMethod::kLbfgs;
  in->hybrid = HybridOptionsFor(in->scene);
  in->lbfgs_options = LbfgsOptionsFor(in->scene);
  in->multistart = SeededMultiStartOptionsFromScene(in->scene);
  std::string why;
  if (!(in->lbfgs ? in->lbfgs_options.IsValid(&why)
                  : in->hybrid.IsValid(&why) && in->multistart.IsValid(&why)))
    return Status::Error(why);

  std::printf("deformplan_optimize: scene %s\n", FLAGS_scene.c_str());
  StatusOr<std::unique_ptr<ScenePlanInputs>> loaded = LoadScenePlanFromFlags(in->scene);
  if (!loaded.ok()) return loaded.status();
  in->loaded = std::move(loaded).value();
  in->scene_plan = in->loaded->scene_plan.get();
  const PlanProblem& plan = in->scene_plan->plan;
  StatusOr<double> max_memory = MaxMemoryBytesFromFlags();
  if (!max_memory.ok()) return max_memory.status();
  if (Status fits = CheckPlanFitsMemory(plan, max_memory.value()); !fits.ok())
    return Status::Error(FLAGS_scene + ": " + fits.message());
  PrintScenePlan(*in->loaded);
  StatusOr<Trajectory> start = StartTrajectory(in->scene, plan);
  if (!start.ok()) return start.status();
  in->start = std::move(start).value();
  if (Status checkpoints = SetUpCheckpoints(in.get()); !checkpoints.ok()) return checkpoints;
  return in;
}

// Runs the chosen optimizer with one progress line per iteration. With solver.starts > 1 the
// kept start replaces in->start (start.csv and start_travel are that start's).
StatusOr<std::pair<RunStatus, PlanResult>> Optimize(RunInputs* inputs) {
  RunInputs& in = *inputs;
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
  // Every start is the scene's guess drawn with its seed, or --initial_trajectory for all.
  // LoadInputs already built the guess of the scene's own seed (the swimmer's wave start
  // solves every frame's drag; it was solved twice).
  const SeededStart make_start = [&](std::uint32_t seed) -> StatusOr<Trajectory> {
    if (!FLAGS_initial_trajectory.empty() || seed == in.scene.initial.seed) return in.start;
    InitialPose initial = in.scene.initial;
    initial.seed = seed;
    return SceneGuess(initial, plan);
  };
  StatusOr<SeededMultiStartResult> run = RunSeededMultiStart(
      plan, in.hybrid, in.multistart, in.scene.initial.seed, make_start, progress);
  if (!run.ok()) return run.status();
  if (in.multistart.starts > 1) {
    std::printf("multi-start: kept start %d of %d (seed %u); costs after %d iterations:",
                run.value().kept, in.multistart.starts,
                in.scene.initial.seed + static_cast<std::uint32_t>(run.value().kept),
                in.multistart.probe_iterations);
    for (double cost : run.value().probe_costs) std::printf(" %.4g", cost);
    std::printf("\n");
  }
  in.start = std::move(run.value().start);
  RunStatus status = StatusOf(run.value().result);
  if (in.multistart.starts > 1)
    status.details["multistart"] = {{"starts", in.multistart.starts},
                                    {"start_iterations", in.multistart.probe_iterations},
                                    {"kept", run.value().kept},
                                    {"probe_costs", run.value().probe_costs}};
  return std::make_pair(std::move(status), PlanResult(std::move(run.value().result)));
}

// --replay: the controller driven open loop from p_0, compared with the plan.
StatusOr<ControllerReplay> Replay(const PlanProblem& plan, const PlanResult& result) {
  StatusOr<ControllerReplay> replay =
      ReplayController(plan, result.dmp_parameters, plan.num_frames, &result.frames);
  if (!replay.ok()) return Status::Error("--replay: " + replay.status().message());
  const PlanComparison& comparison = *replay.value().plan;
  std::printf("replay: %s; centre of mass %.4f m from the plan's at the end (max %.4f m), "
              "travel ratio %.3f (plan %.4f m)\n",
              replay.value().simulation.BriefReport().c_str(), comparison.final_com_gap,
              comparison.max_com_gap, comparison.travel_ratio, comparison.plan_travel);
  return replay;
}

// Every output file, written all together or not at all.
Status WriteOutputs(const RunInputs& in, const RunStatus& run_status, const PlanResult& result,
                    const PlanMetrics& metrics, const ControllerReplay* replay,
                    const std::map<std::string, TaskTermVerdict>& verdicts,
                    std::string* summary) {
  const PlanProblem& plan = in.scene_plan->plan;
  const nlohmann::ordered_json summary_json =
      SummaryJson(in.scene, *in.scene_plan, in.loaded->body, run_status, result, metrics,
                  replay, in.start, verdicts);
  // The optimizers return finite states (hybrid: kNumericalError keeps the last finite one);
  // this is the last line, so that no NaN or Inf ever reaches a file.
  if (const std::string key = FirstNonFiniteNumber(summary_json); !key.empty())
    return Status::Error("summary.json: " + key + " is not finite; no output written");
  if (!result.frames.allFinite())
    return Status::Error("trajectory.csv: the trajectory is not finite; no output written");
  for (const Eigen::Matrix3Xd& forces : result.state.forces)
    if (!forces.allFinite())
      return Status::Error("contact_forces.csv: a force is not finite; no output written");
  *summary = summary_json.dump(2) + "\n";
  std::vector<std::pair<std::string, std::string>> files = {
      {FLAGS_out + "/trajectory.csv", TrajectoryToCsv(plan, result.frames, metrics.clearance)},
      {FLAGS_out + "/start.csv", TrajectoryToCsv(plan, in.start, {})},
      {FLAGS_out + "/controller.json",
       ControllerToJson(plan.dmp, result.tau, result.dmp_parameters)},
      {FLAGS_out + "/log.csv", OptimizationLogCsv(result.log, /*phases=*/!in.lbfgs)},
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

// Test hook for studies (core/study/run_executor.h passes it to one run): with
// DEFORMPLAN_TEST_FAULT=abort the run aborts, with =hang it sleeps until it is killed, so that
// a sweep's failure and deadline handling is tested on real optimizer processes.
void InjectTestFault() {
  const char* fault = std::getenv("DEFORMPLAN_TEST_FAULT");
  if (fault == nullptr) return;
  const std::string name = fault;
  if (name == "abort") std::abort();
  if (name == "hang")
    for (;;) ::pause();
  LOG(FATAL) << "DEFORMPLAN_TEST_FAULT=" << name << " is not abort or hang";
}

int Run() {
  InjectTestFault();
  if (FLAGS_helpscene) {
    std::cout << SceneSchemaHelp();
    return 0;
  }
  if (FLAGS_scene.empty()) return Fail("--scene is required (see --helpscene)");
  if (FLAGS_out.empty()) return Fail("--out is required");
  if (Status flags = ValidateCheckpointFlags(); !flags.ok()) return Fail(flags.message());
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
  RunInputs& in = *inputs.value();
  const PlanProblem& plan = in.scene_plan->plan;

  // Only the hybrid optimizer asks for the stop; the L-BFGS baseline keeps the signals' default.
  if (!in.lbfgs) InstallStopSignals();
  StatusOr<std::pair<RunStatus, PlanResult>> optimized = Optimize(&in);
  if (!optimized.ok()) return Fail(optimized.status().message());
  const auto& [run_status, result] = optimized.value();
  const PlanMetrics metrics = ComputePlanMetrics(plan, result.frames, result.state);
  std::optional<ControllerReplay> replay;
  if (FLAGS_replay) {
    StatusOr<ControllerReplay> run = Replay(plan, result);
    if (!run.ok()) return Fail(run.status().message());
    replay = std::move(run).value();
  }

  const std::map<std::string, TaskTermVerdict> verdicts =
      JudgeTask(plan, result.frames, plan.task.tolerance);
  std::string summary;
  const Status written = WriteOutputs(in, run_status, result, metrics,
                                      replay ? &*replay : nullptr, verdicts, &summary);
  if (!written.ok()) return Fail(written.message());
  if (export_formats) {
    PlanExport request;
    request.out = FLAGS_out;
    request.title = FLAGS_scene;
    request.forces = result.state.forces;
    const Status exported =
        ExportPlan(plan, in.loaded->body, result.frames, *export_formats, request);
    if (!exported.ok()) return Fail("--export: " + exported.message());
    std::printf("%s: exported --export=%s\n", FLAGS_out.c_str(), FLAGS_export.c_str());
  }
  std::printf("%s: %s (%s) after %zu iterations, %.1f s\n%s", FLAGS_out.c_str(),
              JudgedStatus(run_status.status, AllMet(verdicts)).c_str(),
              run_status.solver.c_str(), result.log.size(), result.wall_seconds,
              summary.c_str());
  if (run_status.interrupted) {
    if (in.checkpointed)
      std::printf("interrupted: the state is in %s; continue with --resume\n",
                  in.checkpoint_path.c_str());
    return 3;
  }
  // A finished run leaves no checkpoint: one in --out always means an unfinished run.
  if (in.checkpointed) {
    std::error_code ignored;
    std::filesystem::remove(in.checkpoint_path, ignored);
  }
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
