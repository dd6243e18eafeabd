// --body and --model, the flags of the tools that run a scene's body (deformplan_optimize,
// deformplan_export, deformplan_render): one definition, one doc, one reading of each.
#ifndef DEFORMPLAN_TOOLS_SCENE_BODY_FLAGS_H_
#define DEFORMPLAN_TOOLS_SCENE_BODY_FLAGS_H_

#include <string>

#include "core/base/status.h"
#include "core/body/body.h"
#include "core/scene/scene.h"
#include "solvers/scene_plan.h"

namespace deformplan {

// ObtainSceneBody(scene, --body): the file, checked against the scene, or the scene's body
// precomputed now; a body file's error starts with "--body: ".
StatusOr<Body> BodyFromFlags(const Scene& scene);

// --model parsed; the error starts with "--model: ".
StatusOr<ModelKind> ModelKindFromFlags();

// --model as given ("rs" or "linear"), for summaries.
const std::string& ModelFlag();

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_SCENE_BODY_FLAGS_H_
