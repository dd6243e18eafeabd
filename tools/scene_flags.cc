#include "tools/scene_flags.h"

#include <cstdio>
#include <utility>

#include <gflags/gflags.h>

#include "solvers/scene_body.h"
#include "solvers/scene_drag.h"
#include "tools/scene_body_flags.h"

DEFINE_string(drag, "cubature",
              "Fluid scenes: the drag sum, cubature (the trained patch subset) or full (every "
              "surface patch, for checking).");

namespace deformplan {

StatusOr<std::unique_ptr<ScenePlanInputs>> LoadScenePlanFromFlags(const Scene& scene) {
  StatusOr<ModelKind> model_kind = ModelKindFromFlags();
  if (!model_kind.ok()) return model_kind.status();
  StatusOr<DragSum> drag_sum = ParseDragSum(FLAGS_drag);
  if (!drag_sum.ok()) return Status::Error("--drag: " + drag_sum.status().message());
  auto inputs = std::make_unique<ScenePlanInputs>();
  StatusOr<Body> body = BodyFromFlags(scene);
  if (!body.ok()) return body.status();
  inputs->body = std::move(body).value();
  SceneDragOptions drag_options;
  drag_options.sum = drag_sum.value();
  StatusOr<std::unique_ptr<ScenePlan>> scene_plan = BuildScenePlan(
      scene, inputs->body, model_kind.value(), ImportObstacleMesh, drag_options);
  if (!scene_plan.ok()) return scene_plan.status();
  inputs->scene_plan = std::move(scene_plan).value();
  return inputs;
}

void PrintScenePlan(const ScenePlanInputs& inputs) {
  const ScenePlan& scene_plan = *inputs.scene_plan;
  const PlanProblem& plan = scene_plan.plan;
  if (const FluidDrag* drag = scene_plan.drag.get()) {
    std::printf("drag: %d surface patches (%s)", drag->num_patches(), FLAGS_drag.c_str());
    if (const auto& set = scene_plan.drag_cubature)
      std::printf(", %.2f%% of all, training error %.1f%%, held-out error %.1f%%",
                  100 * set->fraction, 100 * set->train_error, 100 * set->heldout_error);
    std::printf("\n");
  }
  std::printf("body: %d vertices, %d tets, %.3f kg, r = %d (%s model), %zu contact candidates, "
              "%zu kinetic vertices; horizon %d frames x %.3f s\n",
              inputs.body.mesh.num_vertices(), inputs.body.mesh.num_tets(),
              plan.model->total_mass(), plan.model->num_modes(), ModelFlag().c_str(),
              plan.contact_candidates.size(), plan.eom.kinetic_vertices.size(), plan.num_frames,
              plan.time_step);
}

}  // namespace deformplan
