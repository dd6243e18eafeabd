#include "tools/scene_body_flags.h"

#include <gflags/gflags.h>

#include "solvers/scene_body.h"
#include "tools/memory_flags.h"

DEFINE_string(body, "",
              "Precomputed body file (deformplan_precompute) of the scene's body.mesh, with its "
              "body.num_modes and body.material (checked); for a --trajectory, the body it was "
              "planned with. Default: precompute the scene's body now.");
DEFINE_string(model, "rs",
              "Reduced model: rs (rotation-strain) or linear (linear modal); for a --trajectory, "
              "the model it was planned with.");

namespace deformplan {

StatusOr<Body> BodyFromFlags(const Scene& scene) {
  StatusOr<double> max_memory = MaxMemoryBytesFromFlags();
  if (!max_memory.ok()) return max_memory.status();
  StatusOr<Body> body = ObtainSceneBody(scene, FLAGS_body, max_memory.value());
  if (!body.ok() && !FLAGS_body.empty()) return Status::Error("--body: " + body.status().message());
  return body;
}

StatusOr<ModelKind> ModelKindFromFlags() {
  StatusOr<ModelKind> kind = ParseModelKind(FLAGS_model);
  if (!kind.ok()) return Status::Error("--model: " + kind.status().message());
  return kind;
}

const std::string& ModelFlag() { return FLAGS_model; }

}  // namespace deformplan
