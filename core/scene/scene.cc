#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>
#include <glog/logging.h>
#include <nlohmann/json.hpp>

#include "core/base/binary_io.h"
#include "core/scene/scene_schema.h"
#include "core/scene/strict_json.h"

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;

Eigen::Vector3d Vec3(const Json& v) {
  return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}
Json ToJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// The schema admits exactly these names.
InitialGuess ParseGuess(const std::string& name) {
  if (name == "ballistic") return InitialGuess::kBallistic;
  if (name == "wave") return InitialGuess::kWave;
  if (name == "random") return InitialGuess::kRandom;
  CHECK_EQ(name, "static");
  return InitialGuess::kStatic;
}

const char* ToString(InitialGuess guess) {
  switch (guess) {
    case InitialGuess::kStatic: return "static";
    case InitialGuess::kBallistic: return "ballistic";
    case InitialGuess::kWave: return "wave";
    case InitialGuess::kRandom: return "random";
  }
  return "?";
}

// Turns a validated, default-filled document into a Scene, checking the rules that involve
// more than one key. Every error names a key path.
class SceneBuilder {
 public:
  explicit SceneBuilder(const Json& doc) : doc_(doc) {}

  StatusOr<Scene> Build() {
    Scene s{};  // Every field is read from the default-filled document below.
    ReadBody(&s.body);
    s.gravity = Vec3(doc_["gravity"]);
    s.horizon.num_frames = doc_["horizon"]["frames"].get<int>();
    s.horizon.time_step = doc_["horizon"]["time_step"].get<double>();
    ReadEnvironment(&s.environment);
    s.initial.translation = Vec3(doc_["initial"]["translation"]);
    s.initial.rotation = Vec3(doc_["initial"]["rotation"]);
    s.initial.on_ground = doc_["initial"]["on_ground"].get<bool>();
    s.initial.ground_gap = doc_["initial"]["ground_gap"].get<double>();
    if (s.initial.on_ground && !s.environment.ground)
      Fail("initial.on_ground", doc_["initial"]["on_ground"], "needs environment.ground");
    s.initial.guess = ParseGuess(doc_["initial"]["guess"].get<std::string>());
    const Json& wave = doc_["initial"]["wave"];
    s.initial.wave = {wave["frequency"].get<double>(), wave["amplitude"].get<double>(),
                      wave["wavelength"].get<double>(), wave["ramp_time"].get<double>()};
    const Json& random = doc_["initial"]["random"];
    s.initial.random = {random["amplitude"].get<double>(), random["translation"].get<double>(),
                        random["rotation"].get<double>()};
    s.initial.seed = static_cast<std::uint32_t>(doc_["initial"]["seed"].get<int>());
    ReadTask(s.horizon.num_frames, &s.task);
    if (s.initial.guess == InitialGuess::kBallistic) {
      if (!s.task.height) {
        Fail("initial.guess", doc_["initial"]["guess"], "needs task.height (the arc's apex)");
      } else if (!s.initial.on_ground &&  // The height is known only once the body is placed.
                 !(s.task.height->height > -s.gravity.normalized().dot(s.initial.translation))) {
        Fail("task.height.value", doc_["task"]["height"]["value"],
             "must be above the initial centre of mass for initial.guess = \"ballistic\"");
      }
    }
    if (s.initial.guess == InitialGuess::kWave && !s.environment.fluid)
      Fail("initial.guess", doc_["initial"]["guess"], "needs environment.fluid (drag to swim in)");
    s.controller.periodic = doc_["controller"]["periodic"].get<bool>();
    s.controller.num_neurons = doc_["controller"]["neurons"].get<int>();
    s.controller.min_frequency = doc_["controller"]["min_frequency"].get<double>();
    s.controller.frequency_step = doc_["controller"]["frequency_step"].get<double>();
    s.controller.period_candidates = doc_["controller"]["period_candidates"].get<int>();
    s.controller.automatic_grid = doc_["controller"]["frequency_grid"].get<std::string>() == "auto";
    s.controller.grid_to_resolution =
        doc_["controller"]["grid_ceiling"].get<std::string>() == "resolution";
    s.controller.excitation = doc_["controller"]["excitation"].get<double>();
    s.controller.fit_start = doc_["controller"]["fit_start"].get<bool>();
    s.controller.initial_period = doc_["controller"]["initial_period"].get<double>();
    ReadSolver(&s.solver);
    const Json& w = doc_["weights"];
    s.weights = {w["eom"].get<double>(),     w["dmp"].get<double>(),
                 w["env"].get<double>(),     w["shuffle"].get<double>(),
                 w["collision"].get<double>(), w["self_collision"].get<double>()};
    s.regularizers.modal_amplitude = doc_["regularizers"]["modal_amplitude"].get<double>();
    s.regularizers.modal_velocity = doc_["regularizers"]["modal_velocity"].get<double>();
    const Json& c = doc_["contact"];
    s.contact.contact_set.distance_threshold = c["distance_threshold"].get<double>();
    s.contact.contact_set.force_ratio = c["force_ratio"].get<double>();
    s.contact.collision_margin = c["collision_margin"].get<double>();
    s.contact.candidate_spacing = c["candidate_spacing"].get<double>();
    s.contact.touch_distance = c["touch_distance"].get<double>();
    s.contact.final_touch_distance = c["final_touch_distance"].get<double>();
    s.contact.touch_iterations = c["touch_iterations"].get<int>();
    if (doc_.contains("planar")) {
      const Eigen::Vector3d n = Vec3(doc_["planar"]["normal"]);
      const double g = s.gravity.norm();
      if (!(n.norm() > 0)) {
        Fail("planar.normal", doc_["planar"]["normal"], "must be non-zero");
      } else if (g > 0 && std::abs(n.normalized().dot(s.gravity / g)) > 1e-9) {
        Fail("planar.normal", doc_["planar"]["normal"],
             "must be perpendicular to gravity (the plane of motion is vertical)");
      }
      s.planar_normal = n;
    }
    if (!error_.empty()) return Status::Error(error_);
    return s;
  }

 private:
  // Records the first error only: later checks may rely on earlier values being sane.
  void Fail(const std::string& where, const Json& value, const std::string& why) {
    if (error_.empty()) error_ = where + " = " + value.dump() + " " + why;
  }

  int Frame(const std::string& where, const Json& value, int num_frames) {
    const int frame = value.get<int>();
    if (frame > num_frames) {
      Fail(where, value, "is beyond the last frame, horizon.frames = " + std::to_string(num_frames));
    }
    return frame < 0 ? num_frames : frame;
  }

  FrameRange Range(const std::string& where, const Json& term, int num_frames, int min_first) {
    FrameRange r{Frame(where + ".first_frame", term["first_frame"], num_frames),
                 Frame(where + ".last_frame", term["last_frame"], num_frames)};
    if (r.first < min_first) {
      Fail(where + ".first_frame", term["first_frame"],
           "must be >= " + std::to_string(min_first) + " (the term uses the previous frame)");
    }
    if (r.first > r.last) {
      Fail(where + ".first_frame", term["first_frame"], "is after the resolved last_frame " +
                                                            std::to_string(r.last));
    }
    return r;
  }

  void ReadBody(BodySettings* body) {
    const Json& b = doc_["body"];
    body->mesh = b["mesh"].get<std::string>();
    body->scale = b["scale"].get<double>();
    body->size = b["size"].get<double>();
    if (body->size > 0 && body->scale != 1) {
      Fail("body.size", b["size"], "conflicts with body.scale = " + b["scale"].dump() +
                                       ": set only one of them");
    }
    const Json& t = b["tetrahedralization"];
    body->tetrahedralization.method = t["method"].get<std::string>() == "tetgen"
                                          ? TetrahedralizationMethod::kTetGen
                                          : TetrahedralizationMethod::kVoxel;
    body->tetrahedralization.resolution = t["resolution"].get<int>();
    // The schema's enum check admits only the names CubeSplitFromName knows.
    body->tetrahedralization.cell_split = *CubeSplitFromName(t["cell_split"].get<std::string>());
    body->tetrahedralization.tetgen_quality = t["tetgen_quality"].get<double>();
    body->tetrahedralization.tetgen_max_volume = t["tetgen_max_volume"].get<double>();
    const Json& m = b["material"];
    body->material.youngs_modulus = m["youngs_modulus"].get<double>();
    body->material.poisson_ratio = m["poisson_ratio"].get<double>();
    body->material.density = m["density"].get<double>();
    body->num_modes = b["num_modes"].get<int>();
    body->modal_derivatives = b["modal_derivatives"].get<bool>();
  }

  void ReadEnvironment(EnvironmentSettings* env) {
    const Json& e = doc_["environment"];
    const Json& g = e["ground"];
    env->ground.reset();
    if (g["enabled"].get<bool>()) {
      env->ground = GroundPlane{Vec3(g["normal"]), g["height"].get<double>()};
      if (!(env->ground->normal.norm() > 0)) {
        Fail("environment.ground.normal", g["normal"], "must be non-zero");
      }
    }
    for (size_t k = 0; k < e["obstacles"].size(); ++k) {
      const Json& o = e["obstacles"][k];
      const std::string where = "environment.obstacles[" + std::to_string(k) + "]";
      ObstacleSettings obstacle;
      obstacle.mesh = o["mesh"].get<std::string>();
      obstacle.pose.translation = Vec3(o["translation"]);
      obstacle.pose.scale = Vec3(o["scale"]);
      obstacle.pose.rotation = Vec3(o["rotation"]);
      const Eigen::Vector3d euler = Vec3(o["euler_deg"]) * (M_PI / 180);
      if (!euler.isZero(0)) {
        if (!obstacle.pose.rotation.isZero(0)) {
          Fail(where + ".euler_deg", o["euler_deg"],
               "conflicts with " + where + ".rotation = " + o["rotation"].dump() +
                   ": set only one of them");
        }
        const Eigen::AngleAxisd r(Eigen::AngleAxisd(euler.z(), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(euler.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(euler.x(), Eigen::Vector3d::UnitX()));
        obstacle.pose.rotation = r.angle() * r.axis();
      }
      env->obstacles.push_back(obstacle);
    }
    env->friction = e["friction"].get<double>();
    if (e.contains("fluid")) {
      env->fluid = FluidSettings{e["fluid"]["density"].get<double>(),
                                 Vec3(e["fluid"]["velocity"])};
      if (env->ground) {
        Fail("environment.fluid", e["fluid"],
             "needs environment.ground.enabled = false (a scene has a ground or a fluid)");
      }
    }
  }

  void ReadTask(int n, TaskSettings* task) {
    const Json& t = doc_["task"];
    task->tolerance = t["tolerance"].get<double>();
    if (t.contains("com_target")) {
      const Json& x = t["com_target"];
      task->com_target = ComTargetTerm{Vec3(x["point"]),
                                       Frame("task.com_target.frame", x["frame"], n),
                                       x["weight"].get<double>()};
    }
    if (t.contains("com_velocity")) {
      const Json& x = t["com_velocity"];
      task->com_velocity = ComVelocityTerm{Vec3(x["velocity"]), Range("task.com_velocity", x, n, 1),
                                           x["weight"].get<double>()};
    }
    if (t.contains("height")) {
      const Json& x = t["height"];
      task->height = HeightTerm{x["value"].get<double>(), Frame("task.height.frame", x["frame"], n),
                                x["weight"].get<double>()};
      if (!(Vec3(doc_["gravity"]).norm() > 0)) {
        Fail("task.height", x, "needs a non-zero gravity to define 'up'");
      }
    }
    if (t.contains("clearance")) {
      const Json& x = t["clearance"];
      task->clearance = ClearanceTerm{x["value"].get<double>(), Range("task.clearance", x, n, 1),
                                      x["weight"].get<double>()};
      const Json& environment = doc_["environment"];
      if (!environment["ground"]["enabled"].get<bool>() && environment["obstacles"].empty()) {
        Fail("task.clearance", x, "needs a ground or obstacles to keep clear of");
      }
    }
    if (t.contains("orientation")) {
      const Json& x = t["orientation"];
      task->orientation = OrientationTerm{Vec3(x["target"]), Range("task.orientation", x, n, 0),
                                          x["weight"].get<double>()};
    }
    if (t.contains("angular_velocity")) {
      const Json& x = t["angular_velocity"];
      task->angular_velocity = AngularVelocityTerm{
          Vec3(x["vector"]), Range("task.angular_velocity", x, n, 1), x["weight"].get<double>()};
    }
    if (t.contains("waypoints")) {
      const Json& x = t["waypoints"];
      WaypointsTerm term;
      term.weight = x["weight"].get<double>();
      for (size_t k = 0; k < x["points"].size(); ++k) {
        const Json& p = x["points"][k];
        term.points.push_back(
            {Vec3(p["point"]),
             Frame("task.waypoints.points[" + std::to_string(k) + "].frame", p["frame"], n)});
      }
      task->waypoints = term;
    }
  }

  void ReadSolver(SolverSettings* solver) {
    const Json& s = doc_["solver"];
    solver->method = s["method"].get<std::string>() == "lbfgs" ? SolverMethod::kLbfgs
                                                              : SolverMethod::kHybrid;
    solver->outer_iterations = s["outer_iterations"].get<int>();
    solver->lm_iterations = s["lm_iterations"].get<int>();
    solver->function_tolerance = s["function_tolerance"].get<double>();
    solver->gradient_tolerance = s["gradient_tolerance"].get<double>();
    solver->threads = s["threads"].get<int>();
    solver->continuation_factor = s["continuation_factor"].get<double>();
    solver->continuation_iterations = s["continuation_iterations"].get<int>();
    solver->starts = s["starts"].get<int>();
    solver->start_iterations = s["start_iterations"].get<int>();
    solver->spread_periods = s["spread_periods"].get<bool>();
  }

  const Json& doc_;
  std::string error_;
};

Json RangeJson(Json term, const FrameRange& r) {
  term["first_frame"] = r.first;
  term["last_frame"] = r.last;
  return term;
}

const char* MethodName(TetrahedralizationMethod m) {
  switch (m) {
    case TetrahedralizationMethod::kVoxel: return "voxel";
    case TetrahedralizationMethod::kTetGen: return "tetgen";
  }
  LOG(FATAL) << "unhandled TetrahedralizationMethod " << static_cast<int>(m);
  return "";
}

const char* MethodName(SolverMethod m) {
  switch (m) {
    case SolverMethod::kHybrid: return "hybrid";
    case SolverMethod::kLbfgs: return "lbfgs";
  }
  LOG(FATAL) << "unhandled SolverMethod " << static_cast<int>(m);
  return "";
}

// Writes each override's value into `doc` at its key path (creating the groups on the way).
Status ApplyOverrides(const std::vector<SceneOverride>& overrides, Json* doc) {
  for (const SceneOverride& o : overrides) {
    const std::vector<SchemaEntry>& schema = SceneSchema();
    const bool known = std::any_of(schema.begin(), schema.end(), [&](const SchemaEntry& e) {
      return o.key == e.path && e.type != SchemaType::kObject &&
             e.type != SchemaType::kOptionalObject && e.type != SchemaType::kObjectArray;
    });
    if (!known) return Status::Error(o.origin + ": " + o.key + " is not a scene value key");
    Json value;
    try {
      value = Json::parse(o.value);
    } catch (const Json::parse_error&) {
      return Status::Error(o.origin + ": '" + o.value + "' is not a JSON value");
    }
    Json* node = doc;
    std::istringstream path(o.key);
    for (std::string part; std::getline(path, part, '.');) {
      if (node->is_null()) *node = Json::object();  // A group the file leaves to its defaults.
      if (!node->is_object())
        return Status::Error(o.origin + ": " + o.key + ": the file's value on the way is not an object");
      node = &(*node)[part];
    }
    *node = std::move(value);
  }
  return Status::Ok();
}

// A schema message about an overridden key, attributed to where the value came from.
std::string Attribute(const std::vector<SceneOverride>& overrides, const std::string& message) {
  for (const SceneOverride& o : overrides)
    if (message.rfind(o.key + " ", 0) == 0) return o.origin + ": " + message;
  return message;
}

// SceneToJson's sections, one per top-level group that needs more than a line.
Json BodyJson(const BodySettings& b) {
  return {{"mesh", b.mesh},
          {"scale", b.scale},
          {"size", b.size},
          {"tetrahedralization",
           {{"method", MethodName(b.tetrahedralization.method)},
            {"resolution", b.tetrahedralization.resolution},
            {"cell_split", CubeSplitName(b.tetrahedralization.cell_split)},
            {"tetgen_quality", b.tetrahedralization.tetgen_quality},
            {"tetgen_max_volume", b.tetrahedralization.tetgen_max_volume}}},
          {"material",
           {{"youngs_modulus", b.material.youngs_modulus},
            {"poisson_ratio", b.material.poisson_ratio},
            {"density", b.material.density}}},
          {"num_modes", b.num_modes},
          {"modal_derivatives", b.modal_derivatives}};
}

Json EnvironmentJson(const EnvironmentSettings& e) {
  Json ground = {{"enabled", e.ground.has_value()}};
  if (e.ground) {
    ground["height"] = e.ground->height;
    ground["normal"] = ToJson(e.ground->normal);
  }
  Json obstacles = Json::array();
  for (const ObstacleSettings& o : e.obstacles) {
    obstacles.push_back({{"mesh", o.mesh},
                         {"translation", ToJson(o.pose.translation)},
                         {"rotation", ToJson(o.pose.rotation)},
                         {"scale", ToJson(o.pose.scale)}});
  }
  Json environment = {{"ground", ground}, {"obstacles", obstacles}, {"friction", e.friction}};
  if (e.fluid) {
    environment["fluid"] = {{"density", e.fluid->density},
                            {"velocity", ToJson(e.fluid->velocity)}};
  }
  return environment;
}

Json InitialJson(const InitialPose& initial) {
  return {{"translation", ToJson(initial.translation)},
          {"rotation", ToJson(initial.rotation)},
          {"on_ground", initial.on_ground},
          {"ground_gap", initial.ground_gap},
          {"guess", ToString(initial.guess)},
          {"wave", {{"frequency", initial.wave.frequency},
                    {"amplitude", initial.wave.amplitude},
                    {"wavelength", initial.wave.wavelength},
                    {"ramp_time", initial.wave.ramp_time}}},
          {"random", {{"amplitude", initial.random.amplitude},
                      {"translation", initial.random.translation},
                      {"rotation", initial.random.rotation}}},
          {"seed", initial.seed}};
}

Json TaskJson(const TaskSettings& t) {
  Json task = Json::object();
  task["tolerance"] = t.tolerance;
  if (t.com_target) {
    task["com_target"] = {{"point", ToJson(t.com_target->point)},
                          {"frame", t.com_target->frame},
                          {"weight", t.com_target->weight}};
  }
  if (t.com_velocity) {
    task["com_velocity"] = RangeJson({{"velocity", ToJson(t.com_velocity->velocity)},
                                      {"weight", t.com_velocity->weight}},
                                     t.com_velocity->frames);
  }
  if (t.height) {
    task["height"] = {{"value", t.height->height},
                      {"frame", t.height->frame},
                      {"weight", t.height->weight}};
  }
  if (t.clearance) {
    task["clearance"] = RangeJson(
        {{"value", t.clearance->clearance}, {"weight", t.clearance->weight}}, t.clearance->frames);
  }
  if (t.orientation) {
    task["orientation"] = RangeJson(
        {{"target", ToJson(t.orientation->target)}, {"weight", t.orientation->weight}},
        t.orientation->frames);
  }
  if (t.angular_velocity) {
    task["angular_velocity"] = RangeJson({{"vector", ToJson(t.angular_velocity->angular_velocity)},
                                          {"weight", t.angular_velocity->weight}},
                                         t.angular_velocity->frames);
  }
  if (t.waypoints) {
    Json points = Json::array();
    for (const Waypoint& w : t.waypoints->points) {
      points.push_back({{"point", ToJson(w.point)}, {"frame", w.frame}});
    }
    task["waypoints"] = {{"weight", t.waypoints->weight}, {"points", points}};
  }
  return task;
}

}  // namespace

StatusOr<Scene> ParseScene(const std::string& json_text, const std::string& base_dir,
                           const std::string& source, const std::vector<SceneOverride>& overrides) {
  StatusOr<Json> parsed = ParseStrictJson(json_text, source);
  if (!parsed.ok()) return parsed.status();
  Json doc = std::move(parsed).value();
  if (!doc.is_object()) return Status::Error(source + ": a scene is a JSON object");
  if (Status applied = ApplyOverrides(overrides, &doc); !applied.ok()) return applied;
  const Status status = ValidateAndFillScene(&doc, base_dir);
  if (!status.ok()) return Status::Error(source + ": " + Attribute(overrides, status.message()));
  StatusOr<Scene> scene = SceneBuilder(doc).Build();
  if (!scene.ok())
    return Status::Error(source + ": " + Attribute(overrides, scene.status().message()));
  return scene;
}

StatusOr<Scene> LoadScene(const std::string& path, const std::vector<SceneOverride>& overrides) {
  constexpr std::uintmax_t kMaxSceneBytes = 16 << 20;  // A scene is a few kilobytes.
  StatusOr<std::string> text = ReadWholeFile(path, kMaxSceneBytes);
  if (!text.ok()) return Status::Error("scene file " + text.status().message());
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  return ParseScene(text.value(), folder.string(), path, overrides);
}

std::string SceneToJson(const Scene& s) {
  Json doc;
  doc["body"] = BodyJson(s.body);
  doc["environment"] = EnvironmentJson(s.environment);
  doc["gravity"] = ToJson(s.gravity);
  doc["horizon"] = {{"frames", s.horizon.num_frames}, {"time_step", s.horizon.time_step}};
  doc["initial"] = InitialJson(s.initial);
  doc["task"] = TaskJson(s.task);
  doc["controller"] = {{"periodic", s.controller.periodic},
                       {"neurons", s.controller.num_neurons},
                       {"min_frequency", s.controller.min_frequency},
                       {"frequency_step", s.controller.frequency_step},
                       {"period_candidates", s.controller.period_candidates},
                       {"frequency_grid", s.controller.automatic_grid ? "auto" : "fixed"},
                       {"grid_ceiling", s.controller.grid_to_resolution ? "resolution" : "first_mode"},
                       {"excitation", s.controller.excitation},
                       {"fit_start", s.controller.fit_start},
                       {"initial_period", s.controller.initial_period}};
  doc["solver"] = {{"method", MethodName(s.solver.method)},
                   {"outer_iterations", s.solver.outer_iterations},
                   {"lm_iterations", s.solver.lm_iterations},
                   {"function_tolerance", s.solver.function_tolerance},
                   {"gradient_tolerance", s.solver.gradient_tolerance},
                   {"threads", s.solver.threads},
                   {"continuation_factor", s.solver.continuation_factor},
                   {"continuation_iterations", s.solver.continuation_iterations},
                   {"starts", s.solver.starts},
                   {"start_iterations", s.solver.start_iterations},
                   {"spread_periods", s.solver.spread_periods}};
  doc["weights"] = {{"eom", s.weights.eom},
                    {"dmp", s.weights.dmp},
                    {"env", s.weights.env},
                    {"shuffle", s.weights.shuffle},
                    {"collision", s.weights.collision},
                    {"self_collision", s.weights.self_collision}};
  doc["regularizers"] = {{"modal_amplitude", s.regularizers.modal_amplitude},
                         {"modal_velocity", s.regularizers.modal_velocity}};
  doc["contact"] = {{"distance_threshold", s.contact.contact_set.distance_threshold},
                    {"force_ratio", s.contact.contact_set.force_ratio},
                    {"collision_margin", s.contact.collision_margin},
                    {"candidate_spacing", s.contact.candidate_spacing},
                    {"touch_distance", s.contact.touch_distance},
                    {"final_touch_distance", s.contact.final_touch_distance},
                    {"touch_iterations", s.contact.touch_iterations}};
  if (s.planar_normal) doc["planar"] = {{"normal", ToJson(*s.planar_normal)}};
  return doc.dump(2) + "\n";
}

Status SaveScene(const Scene& scene, const std::string& path) {
  std::ofstream file(path);
  file << SceneToJson(scene);
  file.close();
  if (!file) return Status::Error(path + ": cannot write the scene file");
  return Status::Ok();
}

}  // namespace deformplan
