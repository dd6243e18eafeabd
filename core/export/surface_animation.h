// The body's render surface deformed at every frame of a trajectory, and the environment to
// draw with it: the one source of geometry for every exporter and renderer.
//
// How to use it:
//   StatusOr<SurfaceAnimation> animation = AnimateSurface(body, model, frames);
//   // animation->positions[i] and ->normals[i] are 3 × V_s for frame i (column i of `frames`);
//   // animation->triangles indexes them.
//   SceneGeometry world = MakeSceneGeometry(environment, animation.value());
//   // world.ground (two triangles under the motion) and world.obstacles, in world coordinates.
// `frames` is a trajectory as the optimizer writes it (trajectory.csv): column i is p_i =
// (u, c, w) of frame i, n = model.dof() rows.
#ifndef DEFORMPLAN_CORE_EXPORT_SURFACE_ANIMATION_H_
#define DEFORMPLAN_CORE_EXPORT_SURFACE_ANIMATION_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/base/status.h"
#include "core/body/body.h"
#include "core/mesh/surface_mesh.h"
#include "core/model/reduced_model.h"
#include "core/world/environment.h"

namespace deformplan {

struct SurfaceAnimation {
  // 3 × F corner indices, counter-clockwise seen from outside: the user's mesh (the body's
  // embedded render surface), or the tet mesh's boundary when the body has no embedding.
  Eigen::Matrix3Xi triangles;
  // 2 × 3F texture coordinates per triangle corner (column 3f + k), from the user's mesh file
  // (core/export/surface_uvs.h); empty when it has none. The body file keeps no UVs, and
  // normals are always recomputed from the deformed surface.
  Eigen::Matrix2Xd corner_uvs;
  Eigen::Matrix3Xd rest;                    // 3 × V_s rest positions (body frame), m.
  std::vector<Eigen::Matrix3Xd> positions;  // One 3 × V_s per frame: world positions, m.
  std::vector<Eigen::Matrix3Xd>
      normals;  // One 3 × V_s per frame: unit area-weighted vertex normals.

  int num_frames() const { return static_cast<int>(positions.size()); }
  int num_vertices() const { return static_cast<int>(rest.cols()); }
};

// Render vertex k of frame i is Σ_c b_kc v_{t_k,c}(p_i): the barycentric weights b of its tet t_k
// applied to that tet's corners as the reduced model maps them, v_j(p) = R(w) x̂_j(u) + c, so
// the surface moves exactly as the simulated body does. Fails, naming the
// shapes, when `frames` does not have model.dof() rows or has no column, or when the body's mesh
// and the model disagree on the vertex count.
StatusOr<SurfaceAnimation> AnimateSurface(const Body& body, const ReducedModel& model,
                                          const Eigen::MatrixXd& frames);

// Static geometry to draw around the body, world coordinates.
struct SceneGeometry {
  // A square of the ground plane centred under the motion's bounding box, its half side the
  // box's largest half extent plus the body's size (so shadows and a margin fit), two triangles
  // facing up. Absent without a ground.
  std::optional<SurfaceMesh> ground;
  std::vector<SurfaceMesh> obstacles;  // Every obstacle mesh, posed.
};

// `environment` may be null (a fluid scene without ground): no geometry.
SceneGeometry MakeSceneGeometry(const Environment* environment, const SurfaceAnimation& animation);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_SURFACE_ANIMATION_H_
