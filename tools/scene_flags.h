// The flags and loading steps every tool that works on a scene's plan shares: --drag here, with
// --body and --model of scene_body_flags, turned into the scene's body and ScenePlan exactly as
// deformplan_optimize planned it (so a replay runs on the planner's model, drag and contacts).
#ifndef DEFORMPLAN_TOOLS_SCENE_FLAGS_H_
#define DEFORMPLAN_TOOLS_SCENE_FLAGS_H_

#include <memory>

#include <gflags/gflags_declare.h>

#include "core/base/status.h"
#include "core/body/body.h"
#include "core/scene/scene.h"
#include "solvers/scene_plan.h"

DECLARE_string(drag);

namespace deformplan {

// The body and the plan built on it (`scene_plan` points into `body`'s model data).
struct ScenePlanInputs {
  Body body;
  std::unique_ptr<ScenePlan> scene_plan;
};

// --body (or the scene's precompute), --model and --drag; errors name the flag.
StatusOr<std::unique_ptr<ScenePlanInputs>> LoadScenePlanFromFlags(const Scene& scene);

// Prints the drag set (fluid scenes) and one line of body and horizon sizes to stdout.
void PrintScenePlan(const ScenePlanInputs& inputs);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_SCENE_FLAGS_H_
