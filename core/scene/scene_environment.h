// Builds the query-able Environment of a scene's environment settings.
#ifndef DEFORMPLAN_CORE_SCENE_SCENE_ENVIRONMENT_H_
#define DEFORMPLAN_CORE_SCENE_SCENE_ENVIRONMENT_H_

#include <functional>
#include <string>

#include "core/world/environment.h"
#include "core/scene/scene.h"
#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

// Reads a surface mesh file (e.g. through assimp); supplied by the caller so that core's
// scene code does not fix the importer.
using SurfaceMeshLoader = std::function<StatusOr<SurfaceMesh>(const std::string& path)>;

// The ground plane (if enabled) and every obstacle mesh loaded with `load` and placed at its
// pose. Fails with the obstacle's key path (environment.obstacles[k].mesh) and the loader's or
// Environment's message.
StatusOr<Environment> BuildEnvironment(const EnvironmentSettings& settings,
                                       const SurfaceMeshLoader& load);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_SCENE_SCENE_ENVIRONMENT_H_
