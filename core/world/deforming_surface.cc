#include "core/world/deforming_surface.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/world/embree_closest_point.h"

namespace deformplan {

bool DeformingSurfaceOptions::IsValid(std::string* why) const {
  if (neighbourhood_rings < 1) {
    *why = "neighbourhood_rings must be >= 1, got " + std::to_string(neighbourhood_rings);
    return false;
  }
  return true;
}

struct DeformingSurface::Frame {
  SurfaceMesh mesh;  // Double-precision positions (3 × V) for exact distances.
  // 3V + 1 floats shared with Embree; the extra float is the tail Embree may read past the
  // last vertex (16-byte loads of 12-byte vertices).
  std::vector<float> buffer;
  EmbreeGeometryPtr geometry;  // Kept to update its vertex buffer.
  EmbreeScenePtr scene;        // Declared after buffer: released before the buffer is freed.
};

DeformingSurface::DeformingSurface(const SurfaceMesh& rest, int num_frames,
                                   const DeformingSurfaceOptions& options)
    : num_vertices_(rest.num_vertices()), triangles_(rest.triangles) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  CHECK_GE(num_frames, 1);
  const int num_vertices = rest.num_vertices();
  CHECK_GT(rest.num_triangles(), 0);
  CHECK(triangles_.minCoeff() >= 0 && triangles_.maxCoeff() < num_vertices)
      << "triangle index outside [0, " << num_vertices << ")";
  CHECK_EQ(triangles_.maxCoeff() + 1, num_vertices) << "every vertex must belong to a triangle";
  indices_.assign(triangles_.data(), triangles_.data() + triangles_.size());

  // Neighbourhoods: breadth-first over edges, rings − 1 steps, then the incident triangles.
  std::vector<std::vector<int>> vertex_triangles(num_vertices);
  for (int t = 0; t < triangles_.cols(); ++t) {
    for (int k = 0; k < 3; ++k) vertex_triangles[triangles_(k, t)].push_back(t);
  }
  excluded_start_.assign(1, 0);
  std::vector<int> depth(num_vertices, -1);
  for (int j = 0; j < num_vertices; ++j) {
    std::vector<int> ring = {j};
    depth[j] = 0;
    for (size_t head = 0; head < ring.size(); ++head) {
      const int v = ring[head];
      if (depth[v] + 1 >= options.neighbourhood_rings) continue;
      for (int t : vertex_triangles[v]) {
        for (int k = 0; k < 3; ++k) {
          const int w = triangles_(k, t);
          if (depth[w] < 0) {
            depth[w] = depth[v] + 1;
            ring.push_back(w);
          }
        }
      }
    }
    std::vector<int> triangles;
    for (int v : ring) {
      triangles.insert(triangles.end(), vertex_triangles[v].begin(), vertex_triangles[v].end());
      depth[v] = -1;
    }
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    excluded_.insert(excluded_.end(), triangles.begin(), triangles.end());
    excluded_start_.push_back(static_cast<int>(excluded_.size()));
  }

  for (int i = 0; i < num_frames; ++i) {
    auto frame = std::make_unique<Frame>();
    frame->mesh = rest;
    frame->buffer.assign(3 * num_vertices + 1, 0.f);
    frame->geometry = device_.NewGeometry(RTC_GEOMETRY_TYPE_TRIANGLE);
    frame->scene = device_.NewScene();
    // REFIT on the geometry only takes effect in a LOW-quality dynamic scene; otherwise Embree
    // silently rebuilds the BVH at every commit.
    rtcSetSceneFlags(frame->scene.get(), RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(frame->scene.get(), RTC_BUILD_QUALITY_LOW);
    rtcSetGeometryBuildQuality(frame->geometry.get(), RTC_BUILD_QUALITY_REFIT);
    rtcSetSharedGeometryBuffer(frame->geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               frame->buffer.data(), 0, 3 * sizeof(float), num_vertices);
    rtcSetSharedGeometryBuffer(frame->geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               indices_.data(), 0, 3 * sizeof(unsigned), triangles_.cols());
    rtcAttachGeometryByID(frame->scene.get(), frame->geometry.get(), 0);
    frames_.push_back(std::move(frame));
    Update(i, rest.vertices);
  }
}

DeformingSurface::~DeformingSurface() = default;

void DeformingSurface::Update(int frame, const Eigen::Matrix3Xd& positions) {
  CHECK(frame >= 0 && frame < num_frames()) << "frame " << frame;
  Frame& f = *frames_[frame];
  CHECK_EQ(positions.cols(), f.mesh.vertices.cols());
  f.mesh.vertices = positions;
  Eigen::Map<Eigen::Matrix3Xf>(f.buffer.data(), 3, positions.cols()) = positions.cast<float>();
  rtcUpdateGeometryBuffer(f.geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(f.geometry.get());
  rtcCommitScene(f.scene.get());
  const Status status = device_.FirstError();
  CHECK(status.ok()) << status.message();
}

const Eigen::Matrix3Xd& DeformingSurface::positions(int frame) const {
  CHECK(frame >= 0 && frame < num_frames()) << "frame " << frame;
  return frames_[frame]->mesh.vertices;
}

std::optional<SurfacePoint> DeformingSurface::ClosestPoint(int frame, const Eigen::Vector3d& x,
                                                           int excluded_vertex,
                                                           double radius) const {
  CHECK(frame >= 0 && frame < num_frames()) << "frame " << frame;
  CHECK(excluded_vertex >= -1 && excluded_vertex < num_vertices());
  const Frame& f = *frames_[frame];
  TriangleFilter accept;
  if (excluded_vertex >= 0) {
    const int* begin = excluded_.data() + excluded_start_[excluded_vertex];
    const int* end = excluded_.data() + excluded_start_[excluded_vertex + 1];
    accept = [begin, end](int, int triangle) { return !std::binary_search(begin, end, triangle); };
  }
  const ClosestTriangle hit = FindClosestTriangle(f.scene.get(), {&f.mesh}, x, radius, accept);
  if (hit.geometry < 0) return std::nullopt;
  SurfacePoint p;
  p.triangle = hit.triangle;
  p.barycentric = hit.closest.barycentric;
  p.point = hit.closest.point;
  p.distance = std::sqrt(hit.closest.squared_distance);
  const Eigen::Vector3d a = f.mesh.vertices.col(triangles_(0, hit.triangle));
  const Eigen::Vector3d b = f.mesh.vertices.col(triangles_(1, hit.triangle));
  const Eigen::Vector3d c = f.mesh.vertices.col(triangles_(2, hit.triangle));
  const bool behind = (x - p.point).dot((b - a).cross(c - a)) < 0;
  p.signed_distance = behind ? -p.distance : p.distance;
  return p;
}

std::vector<SelfContactCandidate> DeformingSurface::FindSelfContactCandidates(int frame,
                                                                              double radius) const {
  std::vector<SelfContactCandidate> candidates;
  const Eigen::Matrix3Xd& x = positions(frame);
  for (int j = 0; j < x.cols(); ++j) {
    std::optional<SurfacePoint> p = ClosestPoint(frame, x.col(j), j, radius);
    if (p) candidates.push_back({j, *p});
  }
  return candidates;
}

}  // namespace deformplan
