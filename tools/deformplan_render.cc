// deformplan_render: pictures of a planned motion. Loads the scene and its body, deforms the
// body's render surface through the reduced model at every frame of a trajectory, and
// ray-casts PNG frames (core/render) of it on the ground among the obstacles, with the centre
// of mass's path; optionally a strip of evenly spaced frames for a README, and an MP4 made by
// ffmpeg (run as a separate program) when it is installed.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gflags/gflags.h>
#include <glog/logging.h>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/output_folder.h"
#include "core/base/run_program.h"
#include "core/base/staged_file_set.h"
#include "core/export/surface_animation.h"
#include "core/render/motion_camera.h"
#include "core/render/png.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"
#include "solvers/contact_forces_csv.h"
#include "solvers/scene_body.h"
#include "solvers/scene_plan.h"
#include "solvers/trajectory_csv.h"
#include "tools/scene_body_flags.h"
#include "tools/tool_flags.h"

DEFINE_string(scene, "", "Scene file (JSON) the trajectory was planned for.");
DEFINE_string(trajectory, "", "trajectory.csv of a deformplan_optimize or deformplan_simulate "
                              "run (or start.csv), of any length.");
DEFINE_string(out, "", "Output folder (created if missing): frame_NNNN.png, strip.png, video.mp4.");
DEFINE_int32(width, 640, "Frame width, pixels.");
DEFINE_int32(height, 480, "Frame height, pixels.");
DEFINE_int32(every, 1, "Render every N-th frame (> 0); the last frame is always rendered.");
DEFINE_bool(frames, true, "Write the PNG frames (false: only --strip).");
DEFINE_int32(strip, 0, "Also write strip.png: this many evenly spaced frames side by side "
                       "(0: none).");
DEFINE_int32(strip_height, 180, "Height of each frame of the strip, pixels.");
DEFINE_double(camera_azimuth, 0, "Turn the default view about up, degrees.");
DEFINE_double(camera_elevation, 20, "Height of the eye above the side view, degrees.");
DEFINE_double(fov, 40, "Vertical field of view, degrees.");
DEFINE_string(camera_eye, "", "Eye position x,y,z (m), instead of the default view (needs "
                              "--camera_target).");
DEFINE_string(camera_target, "", "Point looked at x,y,z (m), with --camera_eye.");
DEFINE_string(forces, "", "contact_forces.csv of the same run: draw each frame's contact forces "
                          "as arrows at their vertices, the largest half the body's size.");
DEFINE_bool(path, true, "Draw the centre of mass's path and a dot at the frame's.");
DEFINE_bool(shadows, true, "Soft shadows.");
DEFINE_bool(floor, true, "Without a ground (fluid scenes), draw a reference grid behind the "
                         "motion as the camera sees it (not part of the scene).");
DEFINE_bool(mp4, true, "Make video.mp4 from the frames with ffmpeg when it is installed.");
DEFINE_string(ffmpeg, "ffmpeg", "The ffmpeg program (name on $PATH or path).");
DEFINE_double(fps, 0, "Video frame rate; 0: real time (1 / (h · every)).");

namespace deformplan {
namespace {

StatusOr<Eigen::Vector3d> ParsePoint(const std::string& flag, const std::string& text) {
  std::istringstream in(text);
  Eigen::Vector3d p;
  char comma1 = 0, comma2 = 0;
  in >> p.x() >> comma1 >> p.y() >> comma2 >> p.z();
  if (!in || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof() || !p.allFinite())
    return Status::Error("--" + flag + "=" + text + ": expected three numbers x,y,z");
  return p;
}

// A grid spacing of 1, 2 or 5 × 10^k near a quarter of the body's size.
double GridSpacing(double body_size) {
  const double target = std::max(body_size, 1e-3) / 4;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= target) return m * decade;
  return decade;
}

std::string FrameName(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%04d.png", frame);
  return name;
}

// A file of the frame set: frame_NNNN.png.
bool IsFrameFile(const std::string& name) {
  const std::string suffix = ".png";
  return name.rfind("frame_", 0) == 0 && name.size() > suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Inputs {
  std::unique_ptr<ScenePlan> plan;
  SurfaceAnimation animation;
  SceneGeometry geometry;
  Eigen::Matrix3Xd com_path;  // c_i, every frame.
  // Per frame: (tail, head) of each contact-force arrow; empty without --forces.
  std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> arrows;
  Scene scene;
};

StatusOr<Inputs> LoadInputs(ModelKind model_kind) {
  Inputs in;
  StatusOr<Scene> scene = LoadScene(FLAGS_scene);
  if (!scene.ok()) return scene.status();
  in.scene = std::move(scene).value();
  StatusOr<Body> body = BodyFromFlags(in.scene);
  if (!body.ok()) return body.status();
  StatusOr<std::unique_ptr<ScenePlan>> plan =
      BuildScenePlan(in.scene, body.value(), model_kind, ImportObstacleMesh);
  if (!plan.ok()) return plan.status();
  in.plan = std::move(plan).value();
  StatusOr<std::string> text = ReadWholeFile(FLAGS_trajectory);
  if (!text.ok()) return Status::Error("--trajectory: " + text.status().message());
  // Any length and any start: a deformplan_simulate --duration replay is rendered whole.
  StatusOr<Trajectory> frames =
      TrajectoryOfAnyLengthFromCsv(in.plan->plan, text.value(), FLAGS_trajectory);
  if (!frames.ok()) return Status::Error("--trajectory: " + frames.status().message());
  StatusOr<SurfaceAnimation> animation =
      AnimateSurface(body.value(), *in.plan->model, frames.value());
  if (!animation.ok()) return animation.status();
  in.animation = std::move(animation).value();
  in.geometry = MakeSceneGeometry(in.plan->environment.get(), in.animation);
  in.com_path = frames.value().middleRows<3>(in.plan->model->layout().c());
  in.arrows.resize(in.animation.num_frames());
  if (!FLAGS_forces.empty()) {
    StatusOr<std::string> csv = ReadWholeFile(FLAGS_forces);
    if (!csv.ok()) return Status::Error("--forces: " + csv.status().message());
    StatusOr<std::vector<ContactForceRow>> rows =
        ContactForcesFromCsv(csv.value(), in.plan->model->num_vertices(),
                             in.animation.num_frames() - 1, FLAGS_forces);
    if (!rows.ok()) return Status::Error("--forces: " + rows.status().message());
    double largest = 0;
    for (const ContactForceRow& row : rows.value()) largest = std::max(largest, row.force.norm());
    const double scale = largest > 0 ? 0.5 * in.plan->plan.body_size / largest : 0;
    for (const ContactForceRow& row : rows.value()) {
      VertexEvaluation vertex;
      in.plan->model->EvaluateVertices(frames.value().col(row.frame), {row.vertex},
                                       Derivatives::kNone, &vertex);
      const Eigen::Vector3d tail = vertex.positions.col(0);
      in.arrows[row.frame].push_back({tail, tail + scale * row.force});
    }
  }
  return in;
}

Eigen::AlignedBox3d MotionBox(const SurfaceAnimation& animation) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Matrix3Xd& x : animation.positions)
    box.extend(Eigen::AlignedBox3d(x.rowwise().minCoeff(), x.rowwise().maxCoeff()));
  return box;
}

// The camera of --camera_eye and --camera_target (both or neither), parsed before any work.
struct FixedCamera {
  Eigen::Vector3d eye, target;
};

StatusOr<std::optional<FixedCamera>> ParseFixedCamera() {
  if (FLAGS_camera_eye.empty() && FLAGS_camera_target.empty()) return std::optional<FixedCamera>();
  StatusOr<Eigen::Vector3d> eye = ParsePoint("camera_eye", FLAGS_camera_eye);
  if (!eye.ok()) return eye.status();
  StatusOr<Eigen::Vector3d> target = ParsePoint("camera_target", FLAGS_camera_target);
  if (!target.ok()) return target.status();
  return std::optional<FixedCamera>(FixedCamera{eye.value(), target.value()});
}

StatusOr<Camera> ChooseCamera(const Inputs& in, const std::optional<FixedCamera>& fixed,
                              double aspect, ViewFrame* frame) {
  const Eigen::Vector3d travel = in.com_path.col(in.com_path.cols() - 1) - in.com_path.col(0);
  const Scene& scene = in.scene;
  *frame = ChooseViewFrame(scene.environment.ground
                               ? std::optional<Eigen::Vector3d>(scene.environment.ground->normal)
                               : std::nullopt,
                           scene.gravity, scene.planar_normal, travel);
  if (fixed) {
    Camera camera;
    camera.eye = fixed->eye;
    camera.target = fixed->target;
    camera.up = frame->up;
    camera.fov_y_deg = FLAGS_fov;
    std::string why;
    if (!camera.IsValid(&why)) return Status::Error("--camera_eye/--camera_target: " + why);
    return camera;
  }
  ViewSettings view;
  view.azimuth_deg = FLAGS_camera_azimuth;
  view.elevation_deg = FLAGS_camera_elevation;
  view.fov_y_deg = FLAGS_fov;
  std::string why;
  if (!view.IsValid(&why)) return Status::Error("--camera_elevation/--camera_azimuth/--fov: " + why);
  return MotionCamera(MotionBox(in.animation), *frame, view, aspect);
}

StatusOr<std::unique_ptr<Renderer>> MakeRenderer(const Inputs& in, const ViewFrame& view,
                                                 int width, int height) {
  RenderWorld world;
  const Eigen::AlignedBox3d box = MotionBox(in.animation);
  const double body_size = in.plan->plan.body_size;
  if (in.scene.environment.ground) {
    world.ground = in.scene.environment.ground;
  } else if (FLAGS_floor) {
    // Facing the camera's side of the motion, half a body size behind its farthest point: a
    // swimmer seen from above its plane swims over it.
    GroundPlane floor;
    floor.normal = view.side;
    Eigen::RowVectorXd heights(8);
    for (int k = 0; k < 8; ++k)
      heights[k] = view.side.dot(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
    floor.height = heights.minCoeff() - 0.5 * body_size;
    world.ground = floor;
  }
  world.grid_spacing = GridSpacing(body_size);
  world.obstacles = in.geometry.obstacles;
  world.body_triangles = in.animation.triangles;
  world.num_body_vertices = in.animation.num_vertices();
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.shadows = FLAGS_shadows;
  return Renderer::Create(std::move(world), options);
}

StatusOr<RgbImage> RenderFrame(Renderer& renderer, const Camera& camera, const Inputs& in,
                               int frame) {
  FrameOverlay overlay;
  if (FLAGS_path) {
    overlay.path = in.com_path;
    overlay.marker = in.com_path.col(frame);
  }
  overlay.arrows = in.arrows[frame];
  return renderer.Render(camera, in.animation.positions[frame], in.animation.normals[frame],
                         overlay);
}

// video.mp4 from the frames; a missing ffmpeg is reported, not an error.
Status MakeVideo(double fps) {
  if (FindProgram(FLAGS_ffmpeg).empty()) {
    std::printf("ffmpeg not found (--ffmpeg=%s): no video.mp4. Install it with "
                "`apt-get install ffmpeg`, or make one from the frames yourself.\n",
                FLAGS_ffmpeg.c_str());
    return Status::Ok();
  }
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  // yuv420p (what players expect) needs even sizes; the pad filter adds a column or row.
  const Status made = RunProgram({FLAGS_ffmpeg, "-y", "-loglevel", "error", "-framerate", rate,
                                  "-pattern_type", "glob", "-i", FLAGS_out + "/frame_*.png",
                                  "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264",
                                  "-pix_fmt", "yuv420p", FLAGS_out + "/video.mp4"});
  if (!made.ok()) return Status::Error("video.mp4: " + made.message());
  std::printf("%s/video.mp4 at %s frames/s\n", FLAGS_out.c_str(), rate);
  return Status::Ok();
}

int Run() {
  if (FLAGS_scene.empty()) return Fail("--scene is required");
  if (FLAGS_trajectory.empty()) return Fail("--trajectory is required");
  if (FLAGS_out.empty()) return Fail("--out is required");
  if (FLAGS_every < 1) return Fail("--every=" + std::to_string(FLAGS_every) + ": expected > 0");
  if (FLAGS_strip < 0) return Fail("--strip=" + std::to_string(FLAGS_strip) + ": expected >= 0");
  if (FLAGS_strip_height < 16 || FLAGS_strip_height > 4096)
    return Fail("--strip_height=" + std::to_string(FLAGS_strip_height) + ": expected 16 to 4096");
  if (!(FLAGS_fps >= 0)) return Fail("--fps=" + std::to_string(FLAGS_fps) + ": expected >= 0");
  RenderOptions size;
  size.width = FLAGS_width;
  size.height = FLAGS_height;
  std::string why;
  if (!size.IsValid(&why)) return Fail("--width/--height: " + why);
  StatusOr<ModelKind> model_kind = ModelKindFromFlags();
  if (!model_kind.ok()) return Fail(model_kind.status().message());
  if (Status folder = CreateOutputFolder(FLAGS_out); !folder.ok())
    return Fail("--out: " + folder.message());

  StatusOr<std::optional<FixedCamera>> fixed = ParseFixedCamera();
  if (!fixed.ok()) return Fail(fixed.status().message());

  StatusOr<Inputs> inputs = LoadInputs(model_kind.value());
  if (!inputs.ok()) return Fail(inputs.status().message());
  const Inputs& in = inputs.value();
  const int num_frames = in.animation.num_frames();
  if (FLAGS_strip > num_frames)
    return Fail("--strip=" + std::to_string(FLAGS_strip) + ": the trajectory has only " +
                std::to_string(num_frames) + " frames");
  ViewFrame view;
  StatusOr<Camera> camera =
      ChooseCamera(in, fixed.value(), double(FLAGS_width) / FLAGS_height, &view);
  if (!camera.ok()) return Fail(camera.status().message());

  if (FLAGS_frames) {
    StatusOr<std::unique_ptr<Renderer>> renderer = MakeRenderer(in, view, FLAGS_width, FLAGS_height);
    if (!renderer.ok()) return Fail(renderer.status().message());
    std::vector<int> frames;
    for (int i = 0; i < num_frames; i += FLAGS_every) frames.push_back(i);
    if (frames.back() != num_frames - 1) frames.push_back(num_frames - 1);
    // All frames or none: a failure or kill mid-way leaves an earlier run's frames as they were
    // (and video.mp4's glob never mixes two runs' frames).
    StatusOr<StagedFileSet> staged = StagedFileSet::Create(FLAGS_out);
    if (!staged.ok()) return Fail("--out: " + staged.status().message());
    using Clock = std::chrono::steady_clock;
    double render_seconds = 0, write_seconds = 0;
    for (int i : frames) {
      const auto start = Clock::now();
      StatusOr<RgbImage> image = RenderFrame(*renderer.value(), camera.value(), in, i);
      if (!image.ok()) return Fail("frame " + std::to_string(i) + ": " + image.status().message());
      const auto rendered = Clock::now();
      StatusOr<std::string> png = EncodePng(image.value());
      if (!png.ok()) return Fail(FrameName(i) + ": " + png.status().message());
      if (Status written = staged.value().Write(FrameName(i), png.value()); !written.ok())
        return Fail(written.message());
      render_seconds += std::chrono::duration<double>(rendered - start).count();
      write_seconds += std::chrono::duration<double>(Clock::now() - rendered).count();
    }
    if (Status committed = staged.value().Commit(IsFrameFile); !committed.ok())
      return Fail(committed.message());
    std::printf("%s: %zu frames of %d x %d: ray casting %.2f s (%.1f frames/s), PNG encoding "
                "and writing %.2f s\n",
                FLAGS_out.c_str(), frames.size(), FLAGS_width, FLAGS_height, render_seconds,
                frames.size() / render_seconds, write_seconds);
    if (FLAGS_mp4) {
      const double fps = FLAGS_fps > 0 ? FLAGS_fps : 1.0 / (in.scene.horizon.time_step * FLAGS_every);
      if (Status video = MakeVideo(fps); !video.ok()) return Fail(video.message());
    }
  }
  if (FLAGS_strip > 0) {
    const int tile_width = static_cast<int>(std::lround(double(FLAGS_strip_height) * FLAGS_width / FLAGS_height));
    StatusOr<std::unique_ptr<Renderer>> renderer = MakeRenderer(in, view, tile_width, FLAGS_strip_height);
    if (!renderer.ok()) return Fail(renderer.status().message());
    std::vector<RgbImage> tiles;
    for (int i : EvenlySpacedFrames(num_frames, FLAGS_strip)) {
      StatusOr<RgbImage> tile = RenderFrame(*renderer.value(), camera.value(), in, i);
      if (!tile.ok()) return Fail("frame " + std::to_string(i) + ": " + tile.status().message());
      tiles.push_back(std::move(tile).value());
    }
    StatusOr<std::string> png = EncodePng(Strip(tiles, 2), 9);
    if (!png.ok()) return Fail("strip.png: " + png.status().message());
    if (Status written = WriteFilesAtomically({{FLAGS_out + "/strip.png", png.value()}}); !written.ok())
      return Fail(written.message());
    std::printf("%s/strip.png: frames", FLAGS_out.c_str());
    for (int i : EvenlySpacedFrames(num_frames, FLAGS_strip)) std::printf(" %d", i);
    std::printf("\n");
  }
  return 0;
}

}  // namespace
}  // namespace deformplan

int main(int argc, char** argv) {
  deformplan::InitTool(
      "renders a planned motion: deformplan_render --scene=FILE --trajectory=FILE --out=DIR "
      "[flags]",
      __FILE__, &argc, &argv);
  return deformplan::Run();
}
