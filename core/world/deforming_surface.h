// The body's surface at every frame of a trajectory, one Embree scene per frame, refit in place
// when the frame's vertices move; answers closest-point and self-contact candidate queries.
#ifndef DEFORMPLAN_CORE_WORLD_DEFORMING_SURFACE_H_
#define DEFORMPLAN_CORE_WORLD_DEFORMING_SURFACE_H_

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/world/embree_device.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

struct DeformingSurfaceOptions {
  // A vertex's own neighbourhood, skipped by its self-contact queries: the triangles touching
  // any vertex at most rings − 1 edges away (1: only the triangles incident to the vertex).
  int neighbourhood_rings = 2;

  bool IsValid(std::string* why) const;
};

// A point on the surface of one frame.
struct SurfacePoint {
  int triangle = -1;            // Index of the triangle holding the point.
  Eigen::Vector3d barycentric;  // Weights of that triangle's corners (≥ 0, sum 1).
  Eigen::Vector3d point;        // Position, m.
  double distance = 0;          // Distance from the query point, m.
  // Distance signed by the triangle's outward face normal: negative when the query point lies
  // behind the triangle (e.g. a vertex pushed into another part of the body). Only meaningful
  // for parts that face each other: on a convex patch every point is behind its neighbours.
  double signed_distance = 0;
};

// A surface vertex near a non-neighbouring part of the same surface.
struct SelfContactCandidate {
  int vertex = -1;  // Surface vertex index j.
  SurfacePoint closest;
};

// Thread safety: Update of different frames may run concurrently; queries on a frame may run
// concurrently with each other but not with that frame's Update.
class DeformingSurface {
 public:
  // `rest`: V vertices, F triangles (3 × F, CCW from outside); every frame starts at rest.
  // CHECK-fails on invalid options, num_frames < 1 or out-of-range triangle indices.
  DeformingSurface(const SurfaceMesh& rest, int num_frames,
                   const DeformingSurfaceOptions& options = {});
  ~DeformingSurface();
  DeformingSurface(const DeformingSurface&) = delete;
  DeformingSurface& operator=(const DeformingSurface&) = delete;

  // Moves frame `frame` to `positions` (3 × V, m) and refits its BVH (no rebuild).
  void Update(int frame, const Eigen::Matrix3Xd& positions);

  // The point of frame `frame`'s surface closest to x within `radius`, skipping the
  // neighbourhood of `excluded_vertex` (−1: skip nothing); nullopt if none.
  std::optional<SurfacePoint> ClosestPoint(
      int frame, const Eigen::Vector3d& x, int excluded_vertex = -1,
      double radius = std::numeric_limits<double>::infinity()) const;

  // Every vertex whose closest non-neighbouring surface point lies within `radius`, with that
  // point; vertices in increasing order.
  std::vector<SelfContactCandidate> FindSelfContactCandidates(int frame, double radius) const;

  int num_frames() const { return static_cast<int>(frames_.size()); }
  int num_vertices() const { return num_vertices_; }
  const Eigen::Matrix3Xd& positions(int frame) const;
  const Eigen::Matrix3Xi& triangles() const { return triangles_; }

 private:
  struct Frame;

  EmbreeDevice device_;  // First member: outlives every scene and geometry below.
  int num_vertices_;
  Eigen::Matrix3Xi triangles_;
  std::vector<unsigned> indices_;  // 3F, shared by every frame's geometry.
  // Excluded triangles of vertex j: excluded_[excluded_start_[j] .. excluded_start_[j+1]), sorted.
  std::vector<int> excluded_start_;
  std::vector<int> excluded_;
  std::vector<std::unique_ptr<Frame>> frames_;  // Pinned: Embree holds their buffer pointers.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_DEFORMING_SURFACE_H_
