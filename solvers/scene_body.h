// The body a scene runs on, obtained the same way by every tool: loaded from a body file, or
// precomputed from the scene's body settings (mesh, size or scale, tetrahedralization,
// material, modes).
#ifndef DEFORMPLAN_SOLVERS_SCENE_BODY_H_
#define DEFORMPLAN_SOLVERS_SCENE_BODY_H_

#include <string>

#include "core/base/status.h"
#include "core/body/body.h"
#include "core/mesh/surface_mesh.h"
#include "core/scene/scene.h"

namespace deformplan {

// `body_file` non-empty: LoadBody(body_file), refused unless it is the scene's body
// (CheckBodyMatchesScene). Otherwise the scene's mesh is imported and
// precomputed; scene.body.size > 0 scales its longest side to that length (m), else
// scene.body.scale applies.
// `max_memory_bytes`: PrecomputeOptions::max_memory_bytes of that precompute.
StatusOr<Body> ObtainSceneBody(const Scene& scene, const std::string& body_file,
                               double max_memory_bytes = 0);

// OK when `body` (loaded from `body_file`) was made from the scene's body.mesh (same file
// checksum) with its body.num_modes and body.material; otherwise the error names the file,
// the key and both values, since a body of another mesh or size runs without complaint but
// plans for the wrong object.
Status CheckBodyMatchesScene(const Body& body, const Scene& scene, const std::string& body_file);

// Reads an obstacle's surface mesh through assimp as imported (no scaling or repair), the
// SurfaceMeshLoader the tools give BuildScenePlan.
StatusOr<SurfaceMesh> ImportObstacleMesh(const std::string& path);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_SCENE_BODY_H_
