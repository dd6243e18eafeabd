#include "core/scene/scene_environment.h"

#include <utility>
#include <vector>

namespace deformplan {

StatusOr<Environment> BuildEnvironment(const EnvironmentSettings& settings,
                                       const SurfaceMeshLoader& load) {
  std::vector<StaticMesh> meshes;
  for (size_t k = 0; k < settings.obstacles.size(); ++k) {
    const ObstacleSettings& obstacle = settings.obstacles[k];
    StatusOr<SurfaceMesh> mesh = load(obstacle.mesh);
    if (!mesh.ok()) {
      return Status::Error("environment.obstacles[" + std::to_string(k) + "].mesh = '" +
                           obstacle.mesh + "': " + mesh.status().message());
    }
    meshes.push_back({std::move(mesh).value(), obstacle.pose});
  }
  return Environment::Create(settings.ground, std::move(meshes));
}

}  // namespace deformplan
