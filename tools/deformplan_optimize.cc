// deformplan_optimize: spacetime optimization of a scene (method.md §5). Loads the scene,
// precomputes its body (or loads --body), runs the hybrid optimizer with progress on the
// terminal, and writes the trajectory, the controller, the per-iteration log and a summary
// into --out.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <gflags/gflags.h>
#include <glog/logging.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/body_file.h"
#include "core/mesh_import.h"
#include "core/precompute.h"
#include "core/scene.h"
#include "core/scene_schema.h"
#include "solvers/hybrid_optimizer.h"
#include "solvers/plan_metrics.h"
#include "solvers/scene_plan.h"

DEFINE_string(scene, "", "Scene file (JSON); see --helpscene.");
DEFINE_string(out, "", "Output folder (created if missing).");
DEFINE_string(body, "", "Precomputed body file (deformplan_precompute); default: precompute "
                        "the scene's body now.");
DEFINE_bool(helpscene, false, "Print every scene key with its type, default, range and doc.");
DEFINE_string(solver, "", "Override solver.method: hybrid (lbfgs is not available yet).");
DEFINE_int32(outer_iterations, 0, "Override solver.outer_iterations (> 0).");
DEFINE_int32(lm_iterations, 0, "Override solver.lm_iterations (> 0).");
DEFINE_int32(threads, -1, "Override solver.threads (0 = all cores).");
DEFINE_string(model, "rs", "Reduced model: rs (rotation-strain) or linear (linear modal).");
DEFINE_double(relative_tolerance, 1e-4,
              "Stop when the cost falls by less than this fraction over --patience iterations.");
DEFINE_int32(patience, 5, "Outer iterations over which --relative_tolerance is measured.");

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

HybridOptions OptionsFromScene(const SolverSettings& solver) {
  HybridOptions options;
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

std::string TrajectoryCsv(const PlanProblem& plan, const Trajectory& frames) {
  std::ostringstream csv;
  csv.precision(17);
  const int r = plan.model->num_modes();
  csv << "frame,t";
  for (int k = 0; k < r; ++k) csv << ",u" << k;
  csv << ",c_x,c_y,c_z,w_x,w_y,w_z\n";
  for (int i = 0; i < frames.cols(); ++i) {
    csv << i << "," << i * plan.time_step;
    for (int k = 0; k < frames.rows(); ++k) csv << "," << frames(k, i);
    csv << "\n";
  }
  return csv.str();
}

std::string LogCsv(const std::vector<OuterIterationLog>& log) {
  std::ostringstream csv;
  csv.precision(10);
  const PlanTerm terms[] = {PlanTerm::kEom,           PlanTerm::kEnv,
                            PlanTerm::kShuffle,       PlanTerm::kCollision,
                            PlanTerm::kSelfCollision, PlanTerm::kModalAmplitude,
                            PlanTerm::kModalVelocity, PlanTerm::kComTarget,
                            PlanTerm::kComVelocity,   PlanTerm::kHeight,
                            PlanTerm::kOrientation,   PlanTerm::kAngularVelocity,
                            PlanTerm::kWaypoints};
  csv << "iteration,total";
  for (PlanTerm term : terms) csv << "," << ToString(term);
  csv << ",dmp_cost,contacts,contacts_added,contacts_removed,self_contacts,candidates,tau,"
         "qcqp_failures,"
         "seconds_controller,seconds_forces,seconds_trajectory,seconds_total,event\n";
  for (const OuterIterationLog& e : log) {
    csv << e.iteration << "," << e.total_cost;
    for (PlanTerm term : terms) {
      const auto it = e.terms.find(term);
      csv << "," << (it == e.terms.end() ? 0.0 : it->second);
    }
    csv << "," << e.dmp_cost << "," << e.contacts << "," << e.contacts_added << ","
        << e.contacts_removed << "," << e.self_contacts << "," << e.candidates << "," << e.tau
        << "," << e.qcqp_failures
        << "," << e.seconds_controller << "," << e.seconds_forces << ","
        << e.seconds_trajectory << "," << e.seconds_total << ",\"" << e.event << "\"\n";
  }
  return csv.str();
}

std::string ControllerJson(const PlanProblem& plan, const HybridResult& result) {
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

std::string SummaryJson(const ScenePlan& scene_plan, const Body& body, const HybridResult& result,
                        const PlanMetrics& metrics) {
  const PlanProblem& plan = scene_plan.plan;
  nlohmann::ordered_json json;
  json["status"] = ToString(result.status);
  if (!result.message.empty()) json["message"] = result.message;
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
  json["tau"] = result.tau;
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
  if (method == SolverMethod::kLbfgs)
    return Fail("the L-BFGS baseline (--solver=lbfgs) is not implemented in this version");
  const HybridOptions options = OptionsFromScene(scene.value().solver);
  std::string why;
  if (!options.IsValid(&why)) return Fail(why);

  std::printf("deformplan_optimize: scene %s\n", FLAGS_scene.c_str());
  StatusOr<Body> body = ObtainBody(scene.value());
  if (!body.ok()) return Fail(body.status().message());
  const SurfaceMeshLoader load = [](const std::string& path) -> StatusOr<SurfaceMesh> {
    StatusOr<ImportedMesh> mesh = ImportSurfaceMesh(path);
    if (!mesh.ok()) return mesh.status();
    return std::move(mesh).value().mesh;
  };
  StatusOr<std::unique_ptr<ScenePlan>> scene_plan =
      BuildScenePlan(scene.value(), body.value(), model_kind.value(), load);
  if (!scene_plan.ok()) return Fail(scene_plan.status().message());
  const PlanProblem& plan = scene_plan.value()->plan;
  std::printf("body: %d vertices, %d tets, %.3f kg, r = %d (%s model), %zu contact candidates, "
              "%zu kinetic vertices; horizon %d frames x %.3f s\n",
              body.value().mesh.num_vertices(), body.value().mesh.num_tets(),
              plan.model->total_mass(), plan.model->num_modes(), FLAGS_model.c_str(),
              plan.contact_candidates.size(), plan.eom.kinetic_vertices.size(), plan.num_frames,
              plan.time_step);

  const Trajectory start = plan.initial.replicate(1, plan.num_frames + 1);
  double elapsed = 0;
  StatusOr<HybridResult> result = RunHybridOptimizer(
      plan, options, start, [&](const OuterIterationLog& entry) {
        PrintProgress(entry, options.outer_iterations, &elapsed);
      });
  if (!result.ok()) return Fail(result.status().message());
  const PlanMetrics metrics = ComputePlanMetrics(plan, result.value().frames, result.value().state);

  if (mkdir(FLAGS_out.c_str(), 0755) != 0 && errno != EEXIST)
    return Fail(FLAGS_out + ": cannot create the output folder");
  const std::string summary = SummaryJson(*scene_plan.value(), body.value(), result.value(), metrics);
  const Status written = WriteFilesAtomically({
      {FLAGS_out + "/trajectory.csv", TrajectoryCsv(plan, result.value().frames)},
      {FLAGS_out + "/controller.json", ControllerJson(plan, result.value())},
      {FLAGS_out + "/log.csv", LogCsv(result.value().log)},
      {FLAGS_out + "/summary.json", summary},
  });
  if (!written.ok()) return Fail(written.message());
  std::printf("%s: %s after %zu outer iterations, %.1f s\n%s", FLAGS_out.c_str(),
              ToString(result.value().status), result.value().log.size(),
              result.value().wall_seconds, summary.c_str());
  return result.value().status == HybridStatus::kFailed ? 2 : 0;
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
