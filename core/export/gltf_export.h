// The animation as glTF 2.0 (tinygltf): the body as one mesh per frame, each shown only during
// its frame by a STEP scale animation (1 during [t_i, t_{i+1}), 0 otherwise), and the ground
// and obstacles as static meshes. Blender and three.js play it at the plan's frame rate: the
// keys sit at t_i = i h.
//
// Why a node per frame rather than morph targets: three.js binds every morph target of a mesh
// in one shader (a uniform per target, a texture layer per target), which caps a clip at a few
// hundred frames on common GPUs; per-frame nodes have no such cap. When the user's mesh has
// UVs (SurfaceAnimation::corner_uvs), the body carries them as TEXCOORD_0 (one shared list;
// vertices split at UV seams) with the plain body material, so a user can plug in the mesh's
// texture in Blender or three.js. Limits: the file holds every
// frame's positions and normals (24 bytes per render vertex per frame) and one shared index
// list, so its size grows as frames × V_s; all frames sit in one glTF buffer, so a file is
// capped by glTF's 32-bit byte lengths (4 GiB).
//
// Axes: deformplan's world is z-up, glTF's is y-up; a root node rotates by −90° about x, and
// the vertex data stay in deformplan's world coordinates (m). The scene's extras hold
// {"deformplan_frames": T + 1, "deformplan_time_step": h}.
#ifndef DEFORMPLAN_CORE_EXPORT_GLTF_EXPORT_H_
#define DEFORMPLAN_CORE_EXPORT_GLTF_EXPORT_H_

#include <string>

#include "core/base/status.h"
#include "core/export/surface_animation.h"

namespace deformplan {

enum class GltfContainer {
  kBinary,    // .glb: JSON chunk and binary buffer chunk.
  kEmbedded,  // .gltf text with the buffer as a base64 data URI (for inlining into a web page).
};

// The file's bytes. `time_step` h > 0 (s). Fails on h ≤ 0, an animation without frames, or
// more data than one glTF buffer holds.
StatusOr<std::string> AnimationToGltf(const SurfaceAnimation& animation,
                                      const SceneGeometry& geometry, double time_step,
                                      GltfContainer container);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_GLTF_EXPORT_H_
