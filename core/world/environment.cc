#include "core/world/environment.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "core/world/embree_closest_point.h"
#include "core/world/embree_device.h"

namespace deformplan {
namespace {

// Directions of the three parity rays: generic (no axis alignment, pairwise far apart) so that
// a ray rarely grazes an edge of axis-aligned or regular meshes; a majority vote absorbs the
// rare ray that does.
const Eigen::Vector3d kParityDirections[3] = {
    Eigen::Vector3d(0.5377, 0.8236, 0.1799).normalized(),
    Eigen::Vector3d(-0.7152, 0.2118, -0.6660).normalized(),
    Eigen::Vector3d(0.1409, -0.6893, 0.7106).normalized()};

// Below this distance (relative to the coordinates) a point counts as on the surface and the
// normal comes from the face instead of from the direction to the closest point.
constexpr double kOnSurfaceRelative = 1e-12;

// RTCIntersectContext extended with the hit list of one parity ray. Embree passes a pointer to
// `base` to the filter; `base` being the first member makes the cast back valid.
struct ParityContext {
  RTCIntersectContext base;
  std::vector<std::pair<unsigned, unsigned>> hits;  // (geometry, triangle) crossed by the ray.
};

// Records every crossing and rejects it, so the traversal goes on to the end of the ray.
void RecordCrossing(const RTCFilterFunctionNArguments* args) {
  auto* context = reinterpret_cast<ParityContext*>(args->context);
  context->hits.emplace_back(RTCHitN_geomID(args->hit, args->N, 0),
                             RTCHitN_primID(args->hit, args->N, 0));
  args->valid[0] = 0;
}

Eigen::Vector3d FaceNormal(const SurfaceMesh& mesh, int t) {
  const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t));
  const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, t));
  const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, t));
  return (b - a).cross(c - a).normalized();
}

// Ok if every edge is used exactly once in each direction (closed, consistently oriented) and
// the enclosed volume is positive (outward orientation).
Status CheckClosedOutward(const SurfaceMesh& mesh, int index) {
  const std::string name = "environment mesh " + std::to_string(index);
  if (mesh.num_triangles() == 0) return Status::Error(name + " has no triangles");
  if (!mesh.vertices.allFinite()) return Status::Error(name + " has a non-finite vertex");
  std::map<std::pair<int, int>, int> directed_edges;
  double volume6 = 0;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(k, t);
      if (v < 0 || v >= mesh.num_vertices()) {
        return Status::Error(name + ": triangle " + std::to_string(t) + " has vertex index " +
                             std::to_string(v) + " outside [0, " +
                             std::to_string(mesh.num_vertices()) + ")");
      }
      ++directed_edges[{v, mesh.triangles((k + 1) % 3, t)}];
    }
    volume6 += mesh.vertices.col(mesh.triangles(0, t))
                   .dot(mesh.vertices.col(mesh.triangles(1, t))
                            .cross(mesh.vertices.col(mesh.triangles(2, t))));
  }
  for (const auto& [edge, count] : directed_edges) {
    const auto reverse = directed_edges.find({edge.second, edge.first});
    if (count != 1 || reverse == directed_edges.end() || reverse->second != 1) {
      return Status::Error(name + " is not closed and consistently oriented at edge (" +
                           std::to_string(edge.first) + ", " + std::to_string(edge.second) + ")");
    }
  }
  if (!(volume6 > 0)) {
    return Status::Error(name + " encloses volume " + std::to_string(volume6 / 6) +
                         " m^3: triangles must be counter-clockwise seen from outside");
  }
  return Status::Ok();
}

}  // namespace

Eigen::Matrix3Xd MeshPose::Apply(const Eigen::Matrix3Xd& points) const {
  const double angle = rotation.norm();
  const Eigen::Matrix3d r =
      angle > 0 ? Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix()
                : Eigen::Matrix3d::Identity();
  return (r * scale.asDiagonal() * points).colwise() + translation;
}

struct Environment::EmbreeState {
  EmbreeDevice device;  // Declared first: it must outlive the scene.
  EmbreeScenePtr scene;
  std::vector<const SurfaceMesh*> meshes;  // Geometry id → world mesh.
  std::vector<Eigen::AlignedBox3d> bounds;  // World bounding box per mesh.
};

Environment::Environment(Environment&&) = default;
Environment& Environment::operator=(Environment&&) = default;
Environment::~Environment() = default;

StatusOr<Environment> Environment::Create(std::optional<GroundPlane> ground,
                                          std::vector<StaticMesh> meshes) {
  Environment env;
  if (ground) {
    const double length = ground->normal.norm();
    if (!(length > 0) || !std::isfinite(length) || !std::isfinite(ground->height)) {
      return Status::Error("ground plane: normal must be finite and non-zero and height finite");
    }
    ground->normal /= length;
    env.ground_ = ground;
  }
  for (int k = 0; k < static_cast<int>(meshes.size()); ++k) {
    const MeshPose& pose = meshes[k].pose;
    if (!(pose.scale.minCoeff() > 0)) {
      return Status::Error("environment mesh " + std::to_string(k) + ": scale must be > 0, got " +
                           std::to_string(pose.scale.minCoeff()));
    }
    SurfaceMesh world{pose.Apply(meshes[k].mesh.vertices), meshes[k].mesh.triangles};
    const Status status = CheckClosedOutward(world, k);
    if (!status.ok()) return status;
    env.meshes_.push_back(std::move(world));
  }
  if (env.meshes_.empty()) return env;

  env.embree_ = std::make_unique<EmbreeState>();
  EmbreeState& e = *env.embree_;
  e.scene = e.device.NewScene();
  rtcSetSceneFlags(e.scene.get(), RTC_SCENE_FLAG_ROBUST);  // Watertight edges for parity rays.
  for (const SurfaceMesh& mesh : env.meshes_) {
    EmbreeGeometryPtr geometry = e.device.NewGeometry(RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree copies into buffers it owns; the float copy only serves culling and ray parity.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        mesh.num_vertices()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
        mesh.num_triangles()));
    CHECK(vertices != nullptr && indices != nullptr) << e.device.FirstError().message();
    Eigen::Map<Eigen::Matrix3Xf>(vertices, 3, mesh.num_vertices()) = mesh.vertices.cast<float>();
    Eigen::Map<Eigen::Matrix<unsigned, 3, Eigen::Dynamic>>(indices, 3, mesh.num_triangles()) =
        mesh.triangles.cast<unsigned>();
    rtcSetGeometryIntersectFilterFunction(geometry.get(), &RecordCrossing);
    rtcCommitGeometry(geometry.get());
    const unsigned id = rtcAttachGeometry(e.scene.get(), geometry.get());
    CHECK_EQ(id, e.meshes.size()) << "Embree assigns geometry ids in attach order";
    e.meshes.push_back(&mesh);
    e.bounds.emplace_back(mesh.vertices.rowwise().minCoeff(), mesh.vertices.rowwise().maxCoeff());
  }
  rtcCommitScene(e.scene.get());
  const Status status = e.device.FirstError();
  if (!status.ok()) return status;
  return env;
}

bool Environment::InsideMeshes(const Eigen::Vector3d& x) const {
  int inside_votes = 0;
  ParityContext context;
  for (const Eigen::Vector3d& direction : kParityDirections) {
    rtcInitIntersectContext(&context.base);
    context.hits.clear();
    RTCRayHit ray_hit{};
    ray_hit.ray.org_x = static_cast<float>(x.x());
    ray_hit.ray.org_y = static_cast<float>(x.y());
    ray_hit.ray.org_z = static_cast<float>(x.z());
    ray_hit.ray.dir_x = static_cast<float>(direction.x());
    ray_hit.ray.dir_y = static_cast<float>(direction.y());
    ray_hit.ray.dir_z = static_cast<float>(direction.z());
    ray_hit.ray.tnear = 0.f;
    ray_hit.ray.tfar = std::numeric_limits<float>::infinity();
    ray_hit.ray.mask = ~0u;
    ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(embree_->scene.get(), &context.base, &ray_hit);
    // Embree may report a primitive more than once; count each crossing once.
    std::sort(context.hits.begin(), context.hits.end());
    context.hits.erase(std::unique(context.hits.begin(), context.hits.end()), context.hits.end());
    std::vector<int> crossings(meshes_.size(), 0);
    for (const auto& hit : context.hits) ++crossings[hit.first];
    if (std::any_of(crossings.begin(), crossings.end(), [](int n) { return n % 2 == 1; })) {
      ++inside_votes;
    }
  }
  return inside_votes >= 2;
}

std::optional<EnvironmentPoint> Environment::QueryMeshes(const Eigen::Vector3d& x,
                                                         double max_distance) const {
  if (meshes_.empty()) return std::nullopt;
  // Far from every mesh's box: outside all of them and beyond max_distance, no BVH work.
  const bool near_a_box = std::any_of(
      embree_->bounds.begin(), embree_->bounds.end(),
      [&](const Eigen::AlignedBox3d& box) { return box.exteriorDistance(x) <= max_distance; });
  if (!near_a_box) return std::nullopt;

  const bool inside = InsideMeshes(x);
  if (!inside && max_distance < 0) return std::nullopt;
  const ClosestTriangle hit =
      FindClosestTriangle(embree_->scene.get(), embree_->meshes, x,
                          inside ? std::numeric_limits<double>::infinity() : max_distance);
  if (hit.geometry < 0) return std::nullopt;

  EnvironmentPoint result;
  result.mesh = hit.geometry;
  result.triangle = hit.triangle;
  result.closest_point = hit.closest.point;
  const double distance = std::sqrt(hit.closest.squared_distance);
  result.signed_distance = inside ? -distance : distance;
  const Eigen::Vector3d offset = x - hit.closest.point;
  if (distance > kOnSurfaceRelative * (1 + x.lpNorm<Eigen::Infinity>())) {
    result.normal = (inside ? -offset : offset) / distance;
  } else {
    result.normal = FaceNormal(meshes_[hit.geometry], hit.triangle);
  }
  return result;
}

std::optional<EnvironmentPoint> Environment::Query(const Eigen::Vector3d& x,
                                                   double max_distance) const {
  std::optional<EnvironmentPoint> best;
  if (ground_) {
    const double signed_distance = ground_->normal.dot(x) - ground_->height;
    if (signed_distance <= max_distance) {
      best = EnvironmentPoint{x - signed_distance * ground_->normal, signed_distance,
                              ground_->normal, -1, -1};
    }
  }
  std::optional<EnvironmentPoint> mesh = QueryMeshes(x, max_distance);
  if (mesh && (!best || mesh->signed_distance < best->signed_distance)) best = mesh;
  return best;
}

double Environment::SignedDistance(const Eigen::Vector3d& x) const {
  const std::optional<EnvironmentPoint> p = Query(x);
  return p ? p->signed_distance : std::numeric_limits<double>::infinity();
}

bool Environment::IsInside(const Eigen::Vector3d& x) const {
  if (ground_ && ground_->normal.dot(x) < ground_->height) return true;
  return !meshes_.empty() && InsideMeshes(x);
}

}  // namespace deformplan
