// The ray caster: a body's triangles at one frame's positions, on a gridded ground plane among
// static obstacles, lit by one soft light, with the overlay of core/render/overlay.h. Primary
// and shadow rays go through Embree 3; image tiles are shaded in parallel (TBB).
#ifndef DEFORMPLAN_CORE_RENDER_RENDERER_H_
#define DEFORMPLAN_CORE_RENDER_RENDERER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"
#include "core/render/camera.h"
#include "core/render/rgb_image.h"
#include "core/world/environment.h"

namespace deformplan {

// What stays fixed through an animation.
struct RenderWorld {
  std::optional<GroundPlane> ground;  // Drawn with a grid; absent: sky only below the body.
  double grid_spacing = 0.1;          // Ground grid line spacing, m; > 0.
  std::vector<SurfaceMesh> obstacles;  // World coordinates.
  Eigen::Matrix3Xi body_triangles;     // 3 × F indices into the body's vertices.
  int num_body_vertices = 0;
};

struct RenderOptions {
  int width = 640;   // Pixels, [1, 16384].
  int height = 480;  // Pixels, [1, 16384].
  bool shadows = true;
  // Angular diameter of the light, degrees, [0, 45]: the penumbra's width. Each pixel casts
  // one shadow ray toward a stratified point of the light, and a 3 × 3 filter over pixels of
  // the same surface averages nine of them.
  double light_size_deg = 8.0;

  bool IsValid(std::string* why) const;
};

// What changes per frame besides the body's positions.
struct FrameOverlay {
  Eigen::Matrix3Xd path;                                      // 3 × N polyline (e.g. c_i).
  std::optional<Eigen::Vector3d> marker;                      // A dot (this frame's c).
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arrows;  // (tail, head), m.
};

class Renderer {
 public:
  // Fails, naming the field, on invalid options, a non-positive grid spacing, a triangle
  // index out of range or a non-finite obstacle vertex.
  static StatusOr<std::unique_ptr<Renderer>> Create(RenderWorld world,
                                                    const RenderOptions& options);
  ~Renderer();

  // One image of the body at `positions` (3 × num_body_vertices), shaded smoothly with the
  // vertex `normals` interpolated over each triangle (3 × num_body_vertices), or flat with each
  // triangle's own normal when `normals` is empty. Fails on a wrong size or non-finite
  // position, or an Embree error. Not for concurrent calls on one Renderer (the body's
  // geometry is refit in place).
  StatusOr<RgbImage> Render(const Camera& camera, const Eigen::Matrix3Xd& positions,
                            const Eigen::Matrix3Xd& normals, const FrameOverlay& overlay);

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_RENDER_RENDERER_H_
