// The scene schema's table, one function per section of a scene file; SceneSchema()
// (scene_schema.cc) joins them in this, the document's, order.
#ifndef DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_SECTIONS_H_
#define DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_SECTIONS_H_

#include <vector>

#include "core/scene/scene_schema.h"

namespace deformplan {

std::vector<SchemaEntry> BodySchema();  // scene_schema_body.cc: body
std::vector<SchemaEntry> EnvironmentSchema();  // scene_schema_environment.cc: environment
std::vector<SchemaEntry> MotionSchema();  // scene_schema_motion.cc: gravity, horizon, initial
std::vector<SchemaEntry> TaskSchema();  // scene_schema_task.cc: task
std::vector<SchemaEntry> ControllerSchema();  // scene_schema_controller.cc: controller
std::vector<SchemaEntry> SolverSchema();  // scene_schema_solver.cc: solver
std::vector<SchemaEntry> ObjectiveSchema();  // scene_schema_objective.cc: weights, regularizers
std::vector<SchemaEntry> ContactSchema();  // scene_schema_contact.cc: contact
std::vector<SchemaEntry> PlanarSchema();  // scene_schema_planar.cc: planar

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_SECTIONS_H_
