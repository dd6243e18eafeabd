// A scene and its precomputed body turned into what the optimizer runs on: the reduced
// model, the static environment and the PlanProblem.
#ifndef DEFORMPLAN_SOLVERS_SCENE_PLAN_H_
#define DEFORMPLAN_SOLVERS_SCENE_PLAN_H_

#include <memory>
#include <optional>
#include <string>

#include "core/body/body.h"
#include "core/fem/fem.h"
#include "core/world/fluid_drag.h"
#include "core/model/reduced_model.h"
#include "core/scene/scene.h"
#include "core/scene/scene_environment.h"
#include "solvers/plan_problem.h"
#include "solvers/scene_drag.h"

namespace deformplan {

enum class ModelKind {
  kRotationStrain,  // RsModel, fast path (reconstruction cubature when the body has one).
  kLinearModal,     // LinearModalModel: v = R(w)(X + Φu) + c.
};
StatusOr<ModelKind> ParseModelKind(const std::string& name);  // "rs" or "linear".
const char* ToString(ModelKind kind);

// Owns everything PlanProblem points at. Not copyable or movable: `plan` holds pointers
// into the members.
struct ScenePlan {
  FemModel fem;
  std::unique_ptr<ReducedModel> model;
  std::unique_ptr<Environment> environment;  // Null for a fluid scene without ground.
  std::unique_ptr<FluidDrag> drag;           // Fluid scenes: the drag the plan evaluates.
  std::optional<CubatureResult> drag_cubature;  // Its trained set (DragSum::kCubature).
  PlanProblem plan;

  ScenePlan() = default;
  ScenePlan(const ScenePlan&) = delete;
  ScenePlan& operator=(const ScenePlan&) = delete;
};

// A body that starts inside the ground or an obstacle deeper than contact.distance_threshold
// runs (the contact terms push it out) but does not plan what the user meant: the warning,
// naming initial.translation, the depth and the deepest vertex, that BuildScenePlan logs; ""
// when the start is clear.
std::string StartPenetrationWarning(const Scene& scene, const PlanProblem& plan);

// Builds the model from the body (FEM of its tet mesh, its modes and extended basis) and the
// plan from the scene: horizon, initial pose (the body's centre of mass placed at
// scene.initial), contact candidates (the boundary vertices of the tet mesh), the boundary
// triangles for self-collision (when its weight is positive), regularizers, kinetic set
// (the body's "kinetic" cubature, or every vertex), weights with F_ref = M max(|g|, L/t_end²),
// the task, the DMP and planar mode, and for a fluid the drag on the tet mesh's boundary
// triangles as `drag` says (BuildSceneDrag). `load_mesh` reads obstacle meshes.
StatusOr<std::unique_ptr<ScenePlan>> BuildScenePlan(const Scene& scene, const Body& body,
                                                    ModelKind kind,
                                                    const SurfaceMeshLoader& load_mesh,
                                                    const SceneDragOptions& drag = {});

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_SCENE_PLAN_H_
