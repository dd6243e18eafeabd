// deformplan_export: a planned trajectory as files people look at. Loads the scene, obtains its
// body as deformplan_optimize does (precompute, or --body), reads --trajectory (a
// trajectory.csv of that scene) and writes the formats of --format into --out: animation.glb
// (glTF 2.0), obj/frame_NNNN.obj, vtu/frame_NNNN.vtu with animation.pvd, report.html.

#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "core/base/binary_io.h"
#include "core/scene/scene.h"
#include "solvers/plan_export.h"
#include "solvers/scene_body.h"
#include "solvers/scene_plan.h"
#include "solvers/trajectory_csv.h"
#include "tools/scene_body_flags.h"
#include "tools/tool_flags.h"

DEFINE_string(scene, "", "Scene file (JSON) the trajectory was planned for.");
DEFINE_string(trajectory, "", "trajectory.csv written by deformplan_optimize for --scene.");
DEFINE_string(out, "", "Output folder (created if missing).");
DEFINE_string(format, "all",
              "Comma-separated: glb (animation.glb), obj (obj/frame_NNNN.obj), vtu "
              "(vtu/frame_NNNN.vtu + animation.pvd), report (report.html), or all.");

namespace deformplan {
namespace {

int Run() {
  if (FLAGS_scene.empty()) return Fail("--scene is required");
  if (FLAGS_trajectory.empty()) return Fail("--trajectory is required");
  if (FLAGS_out.empty()) return Fail("--out is required");
  StatusOr<std::set<ExportFormat>> formats = ParseExportFormats(FLAGS_format, "--format");
  if (!formats.ok()) return Fail(formats.status().message());
  StatusOr<ModelKind> model_kind = ModelKindFromFlags();
  if (!model_kind.ok()) return Fail(model_kind.status().message());
  StatusOr<std::string> csv = ReadWholeFile(FLAGS_trajectory);
  if (!csv.ok()) return Fail("--trajectory: " + csv.status().message());
  StatusOr<Scene> scene = LoadScene(FLAGS_scene);
  if (!scene.ok()) return Fail(scene.status().message());

  StatusOr<Body> body = BodyFromFlags(scene.value());
  if (!body.ok()) return Fail(body.status().message());
  StatusOr<std::unique_ptr<ScenePlan>> scene_plan =
      BuildScenePlan(scene.value(), body.value(), model_kind.value(), ImportObstacleMesh);
  if (!scene_plan.ok()) return Fail(scene_plan.status().message());
  const PlanProblem& plan = scene_plan.value()->plan;
  StatusOr<Trajectory> frames = TrajectoryFromCsv(plan, csv.value(), FLAGS_trajectory);
  if (!frames.ok()) return Fail("--trajectory: " + frames.status().message());

  PlanExport request;
  request.out = FLAGS_out;
  request.title = FLAGS_scene;
  if (Status written = ExportPlan(plan, body.value(), frames.value(), formats.value(), request);
      !written.ok())
    return Fail(written.message());
  std::printf("%s: exported %d frames (--format=%s)\n", FLAGS_out.c_str(), plan.num_frames + 1,
              FLAGS_format.c_str());
  return 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "exports a plan: deformplan_export --scene=FILE --trajectory=trajectory.csv --out=DIR "
      "[--format=glb,obj,vtu,report|all] [--body=BODY]",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}
