#include "core/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <embree3/rtcore.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include "core/render/overlay.h"
#include "core/world/embree_device.h"

namespace deformplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kInf = std::numeric_limits<float>::infinity();

enum class Surface : std::uint8_t { kSky, kGround, kObstacle, kBody };

// Linear-RGB reflectances and light intensities.
const Eigen::Vector3f kBodyAlbedo(0.80f, 0.30f, 0.08f);
const Eigen::Vector3f kObstacleAlbedo(0.35f, 0.40f, 0.48f);
const Eigen::Vector3f kGroundAlbedo(0.62f, 0.62f, 0.60f);
const Eigen::Vector3f kGridAlbedo(0.30f, 0.30f, 0.30f);
const Eigen::Vector3f kHorizon(0.85f, 0.88f, 0.92f);
const Eigen::Vector3f kZenith(0.42f, 0.58f, 0.85f);
constexpr float kSun = 0.75f;
constexpr float kAmbient = 0.30f;

// What the primary ray of one pixel found, before the shadow filter.
struct PixelSample {
  Surface surface = Surface::kSky;
  Eigen::Vector3f albedo = Eigen::Vector3f::Zero();
  float ambient = 0;   // Hemisphere light reaching the point.
  float direct = 0;    // kSun · max(0, n·L).
  float fog = 0;       // Blend toward the horizon colour.
};

// Whether the ray o + t d, t > 0, meets the box (slab test). Rays that miss the bounds of
// every Embree geometry skip Embree: most ground pixels of a frame are far from the body.
bool RayMeetsBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const RTCBounds& box) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  const double lo[3] = {box.lower_x, box.lower_y, box.lower_z};
  const double hi[3] = {box.upper_x, box.upper_y, box.upper_z};
  for (int k = 0; k < 3; ++k) {
    const double inv = 1.0 / d[k];  // ±∞ for an axis-parallel ray: the slab test still holds.
    double a = (lo[k] - o[k]) * inv, b = (hi[k] - o[k]) * inv;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

bool ValidTriangles(const Eigen::Matrix3Xi& triangles, int num_vertices) {
  return triangles.size() == 0 ||
         (triangles.minCoeff() >= 0 && triangles.maxCoeff() < num_vertices);
}

// The fraction of a pixel of world width `footprint` centred `offset` from a grid line of
// width `line` that the line covers (box filter), faded to the mean coverage line/spacing
// where pixels grow to a quarter of the spacing, so that far grid lines do not alias.
float GridLineCoverage(double coordinate, double spacing, double line, double footprint) {
  const double offset = std::abs(coordinate - spacing * std::floor(coordinate / spacing + 0.5));
  const double overlap = std::max(0.0, std::min(offset + 0.5 * footprint, 0.5 * line) -
                                           std::max(offset - 0.5 * footprint, -0.5 * line));
  const double coverage = std::min(1.0, overlap / footprint);
  const double fade = std::clamp((footprint - 0.25 * spacing) / (0.25 * spacing), 0.0, 1.0);
  return static_cast<float>((1 - fade) * coverage + fade * line / spacing);
}

Eigen::Vector3f SkyColor(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
  const float e = static_cast<float>(std::sqrt(std::clamp(direction.dot(up), 0.0, 1.0)));
  return (1 - e) * kHorizon + e * kZenith;
}

}  // namespace

bool RenderOptions::IsValid(std::string* why) const {
  if (width < 1 || width > 16384 || height < 1 || height > 16384) {
    *why = "image size " + std::to_string(width) + " x " + std::to_string(height) +
           " is not in [1, 16384]²";
    return false;
  }
  if (!(light_size_deg >= 0 && light_size_deg <= 45)) {
    *why = "light_size_deg = " + std::to_string(light_size_deg) + " is not in [0, 45]";
    return false;
  }
  return true;
}

struct Renderer::Impl {
  EmbreeDevice device;  // First: destroyed after every scene and geometry.
  EmbreeScenePtr scene;
  EmbreeGeometryPtr body;
  unsigned body_id = 0;
  float* body_vertices = nullptr;  // Embree's vertex buffer of the body, 3 floats per vertex.
  RenderWorld world;
  RenderOptions options;

  // The body's Embree geometry moved to `positions`, the scene recommitted.
  Status RefitBody(const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xd& normals) {
    if (positions.cols() != world.num_body_vertices)
      return Status::Error("Render: " + std::to_string(positions.cols()) +
                           " body positions for a body of " +
                           std::to_string(world.num_body_vertices) + " vertices");
    if (!positions.allFinite()) return Status::Error("Render: a body position is not finite");
    if (normals.cols() != 0 && normals.cols() != positions.cols())
      return Status::Error("Render: " + std::to_string(normals.cols()) + " normals for " +
                           std::to_string(positions.cols()) + " body positions");
    Eigen::Map<Eigen::Matrix3Xf>(body_vertices, 3, positions.cols()) = positions.cast<float>();
    rtcUpdateGeometryBuffer(body.get(), RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(body.get());
    rtcCommitScene(scene.get());
    return device.FirstError();
  }
};

namespace {

// What stays fixed over one frame's pixels: the view, the light and the ground's frame.
struct FrameSetup {
  FrameSetup(const Camera& camera, const RenderWorld& world, const RenderOptions& options)
      : view(camera, options.width, options.height),
        forward((camera.target - camera.eye).normalized()),
        right(forward.cross(camera.up).normalized()),
        up(world.ground ? world.ground->normal.normalized() : camera.up.normalized()),
        // The light: above, to the left of and behind the camera, so shadows fall back and right.
        light((up + 0.6 * (-right) + 0.5 * (-forward)).normalized()),
        light_a(light.cross(forward).normalized()),
        light_b(light.cross(light_a)),
        light_radius(std::tan(0.5 * options.light_size_deg * kPi / 180.0)),
        view_distance((camera.target - camera.eye).norm()),
        epsilon(static_cast<float>(1e-4 * view_distance)),
        ground_height(world.ground ? world.ground->height / world.ground->normal.norm() : 0),
        ground_e1(up.unitOrthogonal()),
        ground_e2(up.cross(ground_e1)),
        grid_line(0.04 * world.grid_spacing) {}

  CameraView view;
  Eigen::Vector3d forward, right, up;
  Eigen::Vector3d light, light_a, light_b;  // Unit direction to the light and its disc's axes.
  double light_radius;
  double view_distance;
  float epsilon;  // Ray offset off a surface, m.
  double ground_height;
  Eigen::Vector3d ground_e1, ground_e2;
  double grid_line;  // Grid line width, m.
};

// One frame's per-pixel buffers.
struct FrameBuffers {
  FrameBuffers(int width, int height)
      : width(width),
        height(height),
        samples(static_cast<size_t>(width) * height),
        surfaces(samples.size(), Surface::kSky),
        lit(samples.size(), 1.0f),
        frame(width, height) {}

  int width, height;
  std::vector<PixelSample> samples;
  // What the shadow filter reads of the neighbours, packed apart from the samples.
  std::vector<Surface> surfaces;
  std::vector<float> lit;  // 1 where the pixel's shadow ray reached the light.
  Framebuffer frame;
};

// The primary ray of a pixel (Embree for the body and obstacles, the ground analytically),
// its shading terms and one shadow ray toward a stratified point of the light.
struct PixelShader {
  RTCScene scene;
  unsigned body_id;
  const RenderWorld& world;
  bool shadows;
  const Camera& camera;
  const FrameSetup& setup;
  const Eigen::Matrix3Xd& normals;
  const RTCBounds& bounds;
  FrameBuffers* buffers;

  void Shade(int x, int y) const {
    const size_t pixel = static_cast<size_t>(y) * buffers->width + x;
    const Eigen::Vector3d d = setup.view.RayDirection(x + 0.5, y + 0.5);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(camera.eye.x());
    rh.ray.org_y = static_cast<float>(camera.eye.y());
    rh.ray.org_z = static_cast<float>(camera.eye.z());
    rh.ray.dir_x = static_cast<float>(d.x());
    rh.ray.dir_y = static_cast<float>(d.y());
    rh.ray.dir_z = static_cast<float>(d.z());
    rh.ray.tnear = 0;
    rh.ray.tfar = kInf;
    rh.ray.mask = ~0u;
    rh.ray.flags = 0;
    rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    if (RayMeetsBox(camera.eye, d, bounds)) rtcIntersect1(scene, &context, &rh);
    double t = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? rh.ray.tfar : kInf;
    PixelSample& s = buffers->samples[pixel];
    Eigen::Vector3d n;
    const Eigen::Vector3d& up = setup.up;
    const double dn = d.dot(up);
    const double t_ground =
        world.ground && dn < 0 ? (setup.ground_height - camera.eye.dot(up)) / dn : -1;
    if (t_ground > 0 && t_ground < t) {
      t = t_ground;
      s.surface = Surface::kGround;
      n = up;
      ShadeGround(camera.eye + t * d, t, dn, &s);
    } else if (t < kInf) {
      if (rh.hit.geomID == body_id) {
        s.surface = Surface::kBody;
        s.albedo = kBodyAlbedo;
        if (normals.cols() == 0) {
          n = Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
        } else {
          const Eigen::Vector3i tri = world.body_triangles.col(rh.hit.primID);
          n = (1 - rh.hit.u - rh.hit.v) * normals.col(tri[0]) + rh.hit.u * normals.col(tri[1]) +
              rh.hit.v * normals.col(tri[2]);
        }
      } else {
        s.surface = Surface::kObstacle;
        s.albedo = kObstacleAlbedo;
        n = Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
      }
      if (n.norm() > 0) n.normalize();
      if (n.dot(d) > 0) n = -n;  // Two-sided: the side the camera sees.
    } else {
      s.surface = Surface::kSky;
      buffers->frame.color[pixel] = SkyColor(d, up);
      return;
    }
    buffers->surfaces[pixel] = s.surface;
    buffers->frame.depth[pixel] = static_cast<float>(t * d.dot(setup.forward));
    s.ambient = kAmbient * static_cast<float>(0.75 + 0.25 * n.dot(up));
    const double cosine = n.dot(setup.light);
    s.direct = kSun * static_cast<float>(std::max(0.0, cosine));
    if (!shadows || cosine <= 0) return;
    if (Occluded(x, y, camera.eye + t * d, n)) buffers->lit[pixel] = 0;
  }

  // The ground's albedo (anti-aliased grid lines) and haze at point p, ray length t.
  void ShadeGround(const Eigen::Vector3d& p, double t, double dn, PixelSample* s) const {
    const double spacing = world.grid_spacing;
    const double footprint = t * setup.view.pixel_angle() / std::max(-dn, 0.1);
    const float ca = GridLineCoverage(p.dot(setup.ground_e1), spacing, setup.grid_line, footprint);
    const float cb = GridLineCoverage(p.dot(setup.ground_e2), spacing, setup.grid_line, footprint);
    const float line = 1 - (1 - ca) * (1 - cb);
    s->albedo = (1 - line) * kGroundAlbedo + line * kGridAlbedo;
    // Haze 1 − exp(−(t / 6D)²); below 0.05 the first-order term is exact to 2e-6.
    const double haze = t / (6 * setup.view_distance);
    const double h2 = haze * haze;
    s->fog = static_cast<float>(h2 < 0.05 ? h2 : 1 - std::exp(-h2));
  }

  // Whether the shadow ray from `point` (normal n) toward pixel (x, y)'s point of the light
  // disc — a 3 × 3 stratification by pixel position — meets anything.
  bool Occluded(int x, int y, const Eigen::Vector3d& point, const Eigen::Vector3d& n) const {
    const double sa = ((x % 3) - 1) * (2.0 / 3.0), sb = ((y % 3) - 1) * (2.0 / 3.0);
    const Eigen::Vector3d l =
        (setup.light + setup.light_radius * (sa * setup.light_a + sb * setup.light_b))
            .normalized();
    const Eigen::Vector3d o = point + double(setup.epsilon) * n;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray;
    ray.org_x = static_cast<float>(o.x());
    ray.org_y = static_cast<float>(o.y());
    ray.org_z = static_cast<float>(o.z());
    ray.dir_x = static_cast<float>(l.x());
    ray.dir_y = static_cast<float>(l.y());
    ray.dir_z = static_cast<float>(l.z());
    ray.tnear = setup.epsilon;
    ray.tfar = kInf;
    ray.mask = ~0u;
    ray.flags = 0;
    ray.time = 0;
    if (RayMeetsBox(o, l, bounds)) rtcOccluded1(scene, &context, &ray);
    return ray.tfar < 0;  // Embree sets tfar = −∞ on a hit.
  }
};

// The shadow filter — the mean lit fraction over the 3 × 3 neighbours on the same surface —
// and the pixel colours with haze.
void ComposeWithSoftShadows(bool shadows, FrameBuffers* buffers) {
  const int width = buffers->width, height = buffers->height;
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const PixelSample& s = buffers->samples[static_cast<size_t>(y) * width + x];
      if (s.surface == Surface::kSky) continue;
      float fraction_lit = 1;
      if (shadows && s.direct > 0) {  // Only a lit face has a shadow to filter.
        float sum = 0;
        int count = 0;
        for (int yy = std::max(0, y - 1); yy <= std::min(height - 1, y + 1); ++yy) {
          for (int xx = std::max(0, x - 1); xx <= std::min(width - 1, x + 1); ++xx) {
            const size_t k = static_cast<size_t>(yy) * width + xx;
            if (buffers->surfaces[k] != s.surface) continue;
            sum += buffers->lit[k];
            ++count;
          }
        }
        fraction_lit = sum / count;
      }
      const Eigen::Vector3f color = s.albedo * (s.ambient + s.direct * fraction_lit);
      buffers->frame.color[static_cast<size_t>(y) * width + x] =
          (1 - s.fog) * color + s.fog * kHorizon;
    }
  });
}

}  // namespace

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

StatusOr<std::unique_ptr<Renderer>> Renderer::Create(RenderWorld world,
                                                     const RenderOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error("RenderOptions: " + why);
  if (!(world.grid_spacing > 0 && std::isfinite(world.grid_spacing)))
    return Status::Error("RenderWorld.grid_spacing = " + std::to_string(world.grid_spacing) +
                         ": expected a finite value > 0");
  if (world.num_body_vertices <= 0 || world.body_triangles.cols() == 0)
    return Status::Error("RenderWorld: the body has no vertices or no triangles");
  if (!ValidTriangles(world.body_triangles, world.num_body_vertices))
    return Status::Error("RenderWorld.body_triangles: an index is outside [0, " +
                         std::to_string(world.num_body_vertices) + ")");
  auto impl = std::make_unique<Impl>();
  impl->scene = impl->device.NewScene();
  RTCScene scene = impl->scene.get();
  // The body is refit every frame; Embree refits only in a LOW-quality dynamic scene.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_LOW);
  for (size_t k = 0; k < world.obstacles.size(); ++k) {
    const SurfaceMesh& mesh = world.obstacles[k];
    const std::string name = "RenderWorld.obstacles[" + std::to_string(k) + "]";
    if (!mesh.vertices.allFinite()) return Status::Error(name + ": a vertex is not finite");
    if (!ValidTriangles(mesh.triangles, mesh.num_vertices()))
      return Status::Error(name + ": a triangle index is out of range");
    if (mesh.num_triangles() == 0) continue;
    EmbreeGeometryPtr geometry = impl->device.NewGeometry(RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        mesh.num_vertices()));
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
        mesh.num_triangles()));
    if (v == nullptr || t == nullptr) return impl->device.FirstError();
    Eigen::Map<Eigen::Matrix3Xf>(v, 3, mesh.num_vertices()) = mesh.vertices.cast<float>();
    Eigen::Map<Eigen::Matrix<unsigned, 3, Eigen::Dynamic>>(t, 3, mesh.num_triangles()) =
        mesh.triangles.cast<unsigned>();
    rtcCommitGeometry(geometry.get());
    rtcAttachGeometry(scene, geometry.get());
  }
  impl->body = impl->device.NewGeometry(RTC_GEOMETRY_TYPE_TRIANGLE);
  RTCGeometry body = impl->body.get();
  impl->body_vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      body, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      world.num_body_vertices));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      body, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
      world.body_triangles.cols()));
  if (impl->body_vertices == nullptr || t == nullptr) return impl->device.FirstError();
  Eigen::Map<Eigen::Matrix3Xf>(impl->body_vertices, 3, world.num_body_vertices).setZero();
  Eigen::Map<Eigen::Matrix<unsigned, 3, Eigen::Dynamic>>(t, 3, world.body_triangles.cols()) =
      world.body_triangles.cast<unsigned>();
  rtcSetGeometryBuildQuality(body, RTC_BUILD_QUALITY_REFIT);
  rtcCommitGeometry(body);
  impl->body_id = rtcAttachGeometry(scene, body);
  if (Status error = impl->device.FirstError(); !error.ok()) return error;
  impl->world = std::move(world);
  impl->options = options;
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

StatusOr<RgbImage> Renderer::Render(const Camera& camera, const Eigen::Matrix3Xd& positions,
                                    const Eigen::Matrix3Xd& normals, const FrameOverlay& overlay) {
  std::string why;
  if (!camera.IsValid(&why)) return Status::Error("Camera: " + why);
  if (Status refit = impl_->RefitBody(positions, normals); !refit.ok()) return refit;
  RTCBounds bounds;
  rtcGetSceneBounds(impl_->scene.get(), &bounds);

  const int width = impl_->options.width, height = impl_->options.height;
  const FrameSetup setup(camera, impl_->world, impl_->options);
  FrameBuffers buffers(width, height);
  const PixelShader shader{impl_->scene.get(), impl_->body_id, impl_->world,
                           impl_->options.shadows, camera, setup, normals, bounds, &buffers};
  tbb::parallel_for(tbb::blocked_range2d<int>(0, height, 16, 0, width, 16),
                    [&](const tbb::blocked_range2d<int>& tile) {
                      for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
                        for (int x = tile.cols().begin(); x < tile.cols().end(); ++x)
                          shader.Shade(x, y);
                    });
  ComposeWithSoftShadows(impl_->options.shadows, &buffers);
  Framebuffer& frame = buffers.frame;
  const CameraView& view = setup.view;

  LineStyle path_style;
  DrawPolyline(view, overlay.path, path_style, &frame);
  if (overlay.marker) DrawDot(view, *overlay.marker, path_style, 4.0, &frame);
  LineStyle arrow_style;
  arrow_style.color = Eigen::Vector3f(0.75f, 0.02f, 0.02f);
  arrow_style.radius_px = 1.2;
  for (const auto& [tail, head] : overlay.arrows) DrawArrow(view, tail, head, arrow_style, &frame);

  RgbImage image(width, height);
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x)
      image.SetLinear(x, y, frame.color[static_cast<size_t>(y) * width + x]);
  });
  return image;
}

}  // namespace deformplan
