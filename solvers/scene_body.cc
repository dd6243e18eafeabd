#include "solvers/scene_body.h"

#include <utility>

#include "core/body/body_file.h"
#include "core/body/precompute.h"
#include "core/mesh/mesh_import.h"
#include "solvers/scene_options.h"

namespace deformplan {

StatusOr<Body> ObtainSceneBody(const Scene& scene, const std::string& body_file) {
  if (!body_file.empty()) return LoadBody(body_file);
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

StatusOr<SurfaceMesh> ImportObstacleMesh(const std::string& path) {
  StatusOr<ImportedMesh> mesh = ImportSurfaceMesh(path);
  if (!mesh.ok()) return mesh.status();
  return std::move(mesh).value().mesh;
}

}  // namespace deformplan
