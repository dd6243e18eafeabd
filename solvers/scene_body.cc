#include "solvers/scene_body.h"

#include <sstream>
#include <string>
#include <utility>

#include "core/base/binary_io.h"
#include "core/body/body_file.h"
#include "core/body/precompute.h"
#include "core/mesh/mesh_import.h"
#include "solvers/scene_options.h"

namespace deformplan {

Status CheckBodyMatchesScene(const Body& body, const Scene& scene, const std::string& body_file) {
  const std::string prefix = body_file + " does not match the scene: ";
  if (body.modes.cols() != scene.body.num_modes)
    return Status::Error(prefix + "it has " + std::to_string(body.modes.cols()) +
                         " modes, the scene's body.num_modes = " +
                         std::to_string(scene.body.num_modes));
  StatusOr<uint64_t> checksum = FileChecksum(scene.body.mesh);
  if (!checksum.ok()) return Status::Error("body.mesh: " + checksum.status().message());
  if (body.source_mesh_checksum != checksum.value())
    return Status::Error(prefix + "it was made from '" + body.source_mesh +
                         "', whose bytes differ from the scene's body.mesh '" + scene.body.mesh +
                         "' (re-run deformplan_precompute on it)");
  const Material& want = scene.body.material;
  const Material& have = body.material;
  const struct {
    const char* key;
    double scene, body;
  } materials[] = {{"body.material.youngs_modulus", want.youngs_modulus, have.youngs_modulus},
                   {"body.material.poisson_ratio", want.poisson_ratio, have.poisson_ratio},
                   {"body.material.density", want.density, have.density}};
  for (const auto& m : materials) {
    if (m.scene == m.body) continue;
    std::ostringstream message;
    message << prefix << m.key << " = " << m.scene << " in the scene, " << m.body
            << " in the body";
    return Status::Error(message.str());
  }
  return Status::Ok();
}

StatusOr<Body> ObtainSceneBody(const Scene& scene, const std::string& body_file,
                               double max_memory_bytes) {
  if (!body_file.empty()) {
    StatusOr<Body> body = LoadBody(body_file);
    if (!body.ok()) return body.status();
    if (Status s = CheckBodyMatchesScene(body.value(), scene, body_file); !s.ok()) return s;
    return body;
  }
  PrecomputeOptions options = PrecomputeOptionsFromScene(scene.body);
  options.max_memory_bytes = max_memory_bytes;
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
  if (!body.ok()) return body;
  StatusOr<uint64_t> checksum = FileChecksum(scene.body.mesh);
  if (!checksum.ok()) return checksum.status();
  body.value().source_mesh = scene.body.mesh;
  body.value().source_mesh_checksum = checksum.value();
  return body;
}

StatusOr<SurfaceMesh> ImportObstacleMesh(const std::string& path) {
  StatusOr<ImportedMesh> mesh = ImportSurfaceMesh(path);
  if (!mesh.ok()) return mesh.status();
  return std::move(mesh).value().mesh;
}

}  // namespace deformplan
