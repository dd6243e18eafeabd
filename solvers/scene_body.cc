#include "solvers/scene_body.h"

#include <utility>

#include "core/body/body_file.h"
#include "core/body/precompute.h"
#include "core/mesh/mesh_import.h"

namespace deformplan {
namespace {

// The scene's body settings as precompute options.
PrecomputeOptions PrecomputeOptionsFromScene(const BodySettings& body) {
  PrecomputeOptions options;
  options.import.units.mode = MeshScaleOptions::Mode::kUniformScale;
  options.import.units.uniform_scale = body.scale;
  const TetrahedralizationSettings& tets = body.tetrahedralization;
  options.tetrahedralize.method =
      tets.method == TetrahedralizationMethod::kTetGen ? TetMethod::kTetGen : TetMethod::kVoxel;
  options.tetrahedralize.voxel.resolution = tets.resolution;
  options.tetrahedralize.tetgen.max_radius_edge_ratio = tets.tetgen_quality;
  options.tetrahedralize.tetgen.max_volume = tets.tetgen_max_volume;
  options.material = body.material;
  options.modes.num_modes = body.num_modes;
  options.modal_derivatives = body.modal_derivatives;
  return options;
}

}  // namespace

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
