#include "core/scene/scene.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/scene_schema.h"
#include "test/testing/test_meshes.h"

namespace deformplan {
namespace {

using ::testing::HasSubstr;

const std::string kScenes = std::string(DEFORMPLAN_SOURCE_DIR) + "/scenes";

// Every optional group present, Euler angles and "last frame" references included.
constexpr char kFullScene[] = R"({
  "body": {"mesh": "meshes/letter_t.obj", "size": 0.5,
           "tetrahedralization": {"method": "tetgen", "tetgen_quality": 1.2,
                                  "tetgen_max_volume": 1e-5},
           "material": {"youngs_modulus": 3e4, "poisson_ratio": 0.3, "density": 900},
           "num_modes": 6, "modal_derivatives": false},
  "environment": {
    "ground": {"height": 0.1, "normal": [0, 0.1, 1]},
    "obstacles": [{"mesh": "meshes/swimmer.obj", "translation": [1, 0, 0],
                   "euler_deg": [0, 0, 90], "scale": [2, 1, 1]},
                  {"mesh": "meshes/letter_t.obj", "rotation": [0.1, 0.2, 0.3]}],
    "friction": 0.5},
  "gravity": [0, 0, -9.8],
  "horizon": {"frames": 30, "time_step": 0.02},
  "initial": {"translation": [0, 0, 0.4], "rotation": [0, 0, 0.1], "guess": "ballistic",
              "on_ground": true, "ground_gap": 0.002,
              "wave": {"frequency": 1.5, "amplitude": 0.2, "wavelength": 0.8, "ramp_time": 0.5},
              "random": {"amplitude": 0.03, "translation": 0.01, "rotation": 0.02}, "seed": 42},
  "task": {
    "tolerance": 0.05,
    "com_target": {"point": [1, 0, 0.3], "weight": 5},
    "com_velocity": {"velocity": [0.5, 0, 0], "first_frame": 2, "last_frame": 10},
    "height": {"value": 0.7, "frame": 15},
    "clearance": {"value": 0.05, "first_frame": 12, "last_frame": -1, "weight": 3},
    "orientation": {"target": [0, 0, 0], "weight": 0.1},
    "angular_velocity": {"vector": [0, 1, 0], "first_frame": 5},
    "waypoints": {"weight": 2, "points": [{"point": [0.5, 0, 0.3], "frame": 10},
                                          {"point": [1, 0, 0.3], "frame": -1}]}},
  "controller": {"periodic": false, "neurons": 7, "min_frequency": 1, "frequency_step": 0.5,
                 "period_candidates": 30, "frequency_grid": "fixed", "excitation": 0.2,
                 "fit_start": true, "grid_ceiling": "resolution"},
  "solver": {"method": "lbfgs", "outer_iterations": 50, "lm_iterations": 5,
             "function_tolerance": 1e-6, "gradient_tolerance": 1e-9, "threads": 2,
             "continuation_factor": 0.01, "continuation_iterations": 20,
             "starts": 4, "start_iterations": 3},
  "weights": {"eom": 2, "dmp": 0.5, "env": 3, "shuffle": 4, "collision": 5, "self_collision": 6},
  "regularizers": {"modal_amplitude": 0.25, "modal_velocity": 1e-3},
  "contact": {"distance_threshold": 0.02, "force_ratio": 0.05, "collision_margin": 0.003},
  "planar": {"normal": [0, 1, 0]}
})";

TEST(Scene, MinimalSceneTakesTheSchemaDefaults) {
  StatusOr<Scene> scene = ParseScene(R"({"body": {"mesh": "meshes/letter_t.obj"}})", kScenes);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const Scene& s = scene.value();
  EXPECT_EQ(std::filesystem::path(s.body.mesh),
            std::filesystem::path(kScenes + "/meshes/letter_t.obj").lexically_normal());
  EXPECT_EQ(s.body.scale, 1.0);
  EXPECT_EQ(s.controller.min_frequency, 0.2);  // The paper's grid 0.2, 0.4, ..., 5 rad/s.
  EXPECT_EQ(s.controller.frequency_step, 0.2);
  EXPECT_EQ(s.controller.period_candidates, 25);
  EXPECT_EQ(s.initial.guess, InitialGuess::kStatic);
  EXPECT_EQ(s.initial.seed, 0u);
  EXPECT_EQ(s.initial.random.amplitude, 0.05);
  EXPECT_EQ(s.initial.random.translation, 0.0);
  EXPECT_EQ(s.initial.random.rotation, 0.0);
  EXPECT_EQ(s.task.tolerance, 0.1);
  EXPECT_TRUE(s.controller.automatic_grid);
  EXPECT_FALSE(s.controller.grid_to_resolution);
  EXPECT_EQ(s.controller.excitation, 0.05);
  EXPECT_FALSE(s.controller.fit_start);
  EXPECT_EQ(s.controller.initial_period, 0.0);  // The grid's first candidate, as the seed.
  EXPECT_FALSE(s.solver.spread_periods);
  EXPECT_FALSE(s.initial.on_ground);
  EXPECT_EQ(s.initial.ground_gap, 0.001);
  EXPECT_EQ(s.body.tetrahedralization.method, TetrahedralizationMethod::kVoxel);
  EXPECT_EQ(s.body.material.poisson_ratio, 0.4);
  EXPECT_EQ(s.body.material.youngs_modulus, 1e5);
  ASSERT_TRUE(s.environment.ground.has_value());
  EXPECT_EQ(s.environment.ground->normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(s.gravity, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(s.horizon.num_frames, 40);
  EXPECT_EQ(s.solver.method, SolverMethod::kHybrid);
  EXPECT_EQ(s.contact.contact_set.distance_threshold, 0.01);
  // Regularizers are off unless a scene asks for them.
  EXPECT_EQ(s.regularizers.modal_amplitude, 0.0);
  EXPECT_EQ(s.regularizers.modal_velocity, 0.0);
  EXPECT_FALSE(s.environment.fluid || s.task.com_target || s.task.waypoints || s.planar_normal);
}

TEST(Scene, FullSceneRoundTrips) {
  StatusOr<Scene> first = ParseScene(kFullScene, kScenes);
  ASSERT_TRUE(first.ok()) << first.status().message();
  const std::string written = SceneToJson(first.value());
  // The written document holds absolute paths, so it loads from anywhere.
  StatusOr<Scene> second = ParseScene(written, "/nonexistent-folder");
  ASSERT_TRUE(second.ok()) << second.status().message();
  EXPECT_EQ(SceneToJson(second.value()), written);

  const Scene& a = first.value();
  const Scene& b = second.value();
  EXPECT_EQ(a.body.mesh, b.body.mesh);
  EXPECT_EQ(b.body.size, 0.5);
  EXPECT_EQ(b.body.tetrahedralization.method, TetrahedralizationMethod::kTetGen);
  EXPECT_EQ(b.body.material.density, 900);
  EXPECT_FALSE(b.body.modal_derivatives);
  ASSERT_EQ(b.environment.obstacles.size(), 2u);
  EXPECT_EQ(b.environment.obstacles[0].pose.scale, Eigen::Vector3d(2, 1, 1));
  EXPECT_LT((b.environment.obstacles[0].pose.rotation - Eigen::Vector3d(0, 0, M_PI / 2)).norm(),
            1e-15);
  EXPECT_EQ(b.environment.obstacles[1].pose.rotation, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(b.task.com_target->frame, 30);  // Default -1 resolved to the last frame.
  EXPECT_EQ(b.task.clearance->frames.first, 12);
  EXPECT_EQ(b.task.clearance->frames.last, 30);
  EXPECT_EQ(b.task.clearance->clearance, 0.05);
  EXPECT_EQ(b.task.com_velocity->frames.first, 2);
  EXPECT_EQ(b.task.com_velocity->frames.last, 10);
  EXPECT_EQ(b.task.angular_velocity->frames.last, 30);
  ASSERT_EQ(b.task.waypoints->points.size(), 2u);
  EXPECT_EQ(b.task.waypoints->points[1].frame, 30);
  EXPECT_EQ(b.solver.method, SolverMethod::kLbfgs);
  EXPECT_EQ(b.weights.self_collision, 6);
  EXPECT_EQ(b.regularizers.modal_amplitude, 0.25);
  EXPECT_EQ(b.regularizers.modal_velocity, 1e-3);
  EXPECT_EQ(b.contact.collision_margin, 0.003);
  EXPECT_EQ(*b.planar_normal, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(a.initial.rotation, b.initial.rotation);
  EXPECT_EQ(b.initial.guess, InitialGuess::kBallistic);
  EXPECT_TRUE(b.initial.on_ground);
  EXPECT_EQ(b.initial.ground_gap, 0.002);
  EXPECT_EQ(b.initial.wave.frequency, 1.5);
  EXPECT_EQ(b.initial.wave.amplitude, 0.2);
  EXPECT_EQ(b.initial.wave.wavelength, 0.8);
  EXPECT_EQ(b.initial.wave.ramp_time, 0.5);
  EXPECT_EQ(b.controller.min_frequency, 1.0);
  EXPECT_EQ(b.controller.frequency_step, 0.5);
  EXPECT_EQ(b.controller.period_candidates, 30);
  EXPECT_FALSE(b.controller.automatic_grid);
  EXPECT_TRUE(b.controller.grid_to_resolution);
  EXPECT_EQ(b.controller.excitation, 0.2);
  EXPECT_TRUE(b.controller.fit_start);
  EXPECT_EQ(b.initial.seed, 42u);
  EXPECT_EQ(b.initial.random.amplitude, 0.03);
  EXPECT_EQ(b.initial.random.translation, 0.01);
  EXPECT_EQ(b.initial.random.rotation, 0.02);
  EXPECT_EQ(b.task.tolerance, 0.05);
  EXPECT_EQ(b.solver.continuation_factor, 0.01);
  EXPECT_EQ(b.solver.continuation_iterations, 20);
  EXPECT_EQ(b.solver.starts, 4);
  EXPECT_EQ(b.solver.start_iterations, 3);
}

struct BadScene {
  const char* name;
  std::string json;
  std::vector<std::string> expected;  // Substrings the error must contain.
};

std::vector<BadScene> BadScenes() {
  const std::string mesh = R"("mesh": "meshes/letter_t.obj")";
  return {
      {"unknown key", R"({"body": {)" + mesh + R"(, "materal": {}}})", {"'body.materal'"}},
      {"unknown array key",
       R"({"body": {)" + mesh + R"(}, "environment": {"obstacles": [{"mesh": "meshes/swimmer.obj",
          "colour": "red"}]}})",
       {"'environment.obstacles[0].colour'"}},
      {"wrong type", R"({"body": {)" + mesh + R"(, "material": {"poisson_ratio": "0.3"}}})",
       {"body.material.poisson_ratio = \"0.3\"", "a number"}},
      {"not an integer", R"({"body": {)" + mesh + R"(}, "horizon": {"frames": 2.5}})",
       {"horizon.frames = 2.5", "an integer"}},
      {"not a vector", R"({"body": {)" + mesh + R"(}, "gravity": [0, -9.81]})",
       {"gravity = [0,-9.81]", "3 numbers"}},
      {"out of range", R"({"body": {)" + mesh + R"(, "material": {"poisson_ratio": 0.7}}})",
       {"body.material.poisson_ratio = 0.7", "(-1, 0.5)"}},
      {"vector component out of range",
       R"({"body": {)" + mesh + R"(}, "environment": {"obstacles": [{"mesh": "meshes/swimmer.obj",
          "scale": [1, 0, 1]}]}})",
       {"environment.obstacles[0].scale = [1,0,1]"}},
      {"bad choice",
       R"({"body": {)" + mesh + R"(, "tetrahedralization": {"method": "delaunay"}}})",
       {"body.tetrahedralization.method = \"delaunay\"", "voxel|tetgen"}},
      {"missing file", R"({"body": {"mesh": "meshes/nope.obj"}})",
       {"body.mesh = \"meshes/nope.obj\"", "no such file"}},
      {"missing required key", R"({"body": {}})", {"'body.mesh'"}},
      {"malformed JSON", R"({"body": {"mesh": }})", {"malformed JSON"}},
      {"frame beyond the horizon",
       R"({"body": {)" + mesh + R"(}, "task": {"height": {"value": 1, "frame": 50}}})",
       {"task.height.frame = 50", "horizon.frames = 40"}},
      {"clearance not positive",
       R"({"body": {)" + mesh + R"(}, "task": {"clearance": {"value": 0, "first_frame": 5, "last_frame": 6}}})",
       {"task.clearance.value = 0"}},
      {"clearance without a world",
       R"({"body": {)" + mesh + R"(}, "environment": {"ground": {"enabled": false}},
          "task": {"clearance": {"value": 0.1, "first_frame": 5, "last_frame": 6}}})",
       {"task.clearance", "ground or obstacles"}},
      {"wave guess without a fluid",
       R"({"body": {)" + mesh + R"(}, "initial": {"guess": "wave"}})",
       {"initial.guess", "environment.fluid"}},
      {"wave amplitude above the body length",
       R"({"body": {)" + mesh + R"(}, "initial": {"random": {"amplitude": 1.5}}})",
       {"initial.random.amplitude", "1.5"}},
      {"negative seed",
       R"({"body": {)" + mesh + R"(}, "initial": {"seed": -1}})",
       {"initial.seed", "-1"}},
      {"unknown frequency grid",
       R"({"body": {)" + mesh + R"(}, "controller": {"frequency_grid": "log"}})",
       {"controller.frequency_grid", "log"}},
      {"unknown grid ceiling",
       R"({"body": {)" + mesh + R"(}, "controller": {"grid_ceiling": "fast"}})",
       {"controller.grid_ceiling", "fast"}},
      {"wave amplitude above 1",
       R"({"body": {)" + mesh + R"(}, "initial": {"wave": {"amplitude": 1.5}}})",
       {"initial.wave.amplitude", "1.5"}},
      {"ballistic guess without a height task",
       R"({"body": {)" + mesh + R"(}, "initial": {"guess": "ballistic"}})",
       {"initial.guess = \"ballistic\"", "task.height"}},
      {"ballistic apex below the start",
       R"({"body": {)" + mesh + R"(}, "initial": {"translation": [0, 0, 0.5], "guess": "ballistic"},
          "task": {"height": {"value": 0.4, "frame": 20}}})",
       {"task.height.value = 0.4", "above the initial centre of mass"}},
      {"on the ground without a ground",
       R"({"body": {)" + mesh + R"(}, "environment": {"ground": {"enabled": false}},
          "initial": {"on_ground": true}})",
       {"initial.on_ground = true", "environment.ground"}},
      {"negative ground gap",
       R"({"body": {)" + mesh + R"(}, "initial": {"on_ground": true, "ground_gap": -0.01}})",
       {"initial.ground_gap = -0.01"}},
      {"fluid with ground", R"({"body": {)" + mesh + R"(}, "environment": {"fluid": {}}})",
       {"environment.fluid", "ground.enabled"}},
      {"planar normal along gravity", R"({"body": {)" + mesh + R"(}, "planar": {"normal": [0, 0, 1]}})",
       {"planar.normal = [0,0,1]", "perpendicular"}},
      {"negative regularizer",
       R"({"body": {)" + mesh + R"(}, "regularizers": {"modal_amplitude": -0.1}})",
       {"regularizers.modal_amplitude = -0.1", "[0, 1e+06]"}},
      {"regularizer beyond its range",
       R"({"body": {)" + mesh + R"(}, "regularizers": {"modal_velocity": 2e6}})",
       {"regularizers.modal_velocity = 2000000.0", "[0, 1e+06]"}},
      {"regularizer of the wrong type",
       R"({"body": {)" + mesh + R"(}, "regularizers": {"modal_velocity": true}})",
       {"regularizers.modal_velocity = true", "a number"}},
      {"unknown regularizer",
       R"({"body": {)" + mesh + R"(}, "regularizers": {"control_smoothness": 1}})",
       {"'regularizers.control_smoothness'", "modal_amplitude, modal_velocity"}},
      {"no start at all",
       R"({"body": {)" + mesh + R"(}, "solver": {"starts": 0}})",
       {"solver.starts = 0", "[1, 64]"}},
      {"a start of no iterations",
       R"({"body": {)" + mesh + R"(}, "solver": {"start_iterations": 0}})",
       {"solver.start_iterations = 0", "[1, 1000]"}},
      {"size and scale", R"({"body": {)" + mesh + R"(, "size": 1, "scale": 2}})",
       {"body.size = 1", "body.scale = 2"}},
  };
}

TEST(Scene, EveryKindOfBadSceneNamesTheKeyAndValue) {
  for (const BadScene& bad : BadScenes()) {
    StatusOr<Scene> scene = ParseScene(bad.json, kScenes, "test.json");
    ASSERT_FALSE(scene.ok()) << bad.name;
    EXPECT_THAT(scene.status().message(), HasSubstr("test.json: ")) << bad.name;
    for (const std::string& part : bad.expected) {
      EXPECT_THAT(scene.status().message(), HasSubstr(part)) << bad.name;
    }
  }
}

TEST(Scene, LoadsTheShippedScenesAndNamesAMissingFile) {
  for (const char* name : {"letter_t_jump.json", "letter_t_jump_ballistic.json", "swimmer.json", "swimmer_random.json", "swimmer_wave.json",
                           "fish_swim.json", "spider_swim_static.json",
                           "spider_swim_random.json", "letter_t_walk.json",
                           "letter_t_far.json"}) {
    StatusOr<Scene> scene = LoadScene(kScenes + "/" + name);
    EXPECT_TRUE(scene.ok()) << name << ": " << scene.status().message();
  }
  StatusOr<Scene> missing = LoadScene(kScenes + "/none.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.status().message(), HasSubstr("none.json"));
}

TEST(Scene, SaveThenLoadGivesTheSameScene) {
  StatusOr<Scene> scene = LoadScene(kScenes + "/swimmer.json");
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const std::string path = std::string(DEFORMPLAN_BINARY_DIR) + "/scene_test_swimmer.json";
  ASSERT_TRUE(SaveScene(scene.value(), path).ok());
  StatusOr<Scene> again = LoadScene(path);
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(SceneToJson(again.value()), SceneToJson(scene.value()));
  EXPECT_TRUE(again.value().environment.fluid.has_value());
  EXPECT_FALSE(again.value().environment.ground.has_value());
}

TEST(Scene, ShippedMeshesAreClosedAndOutward) {
  // Environment::Create rejects open, inconsistently oriented or inward meshes.
  for (const char* name : {"letter_t.obj", "swimmer.obj"}) {
    const SurfaceMesh mesh = testing_meshes::ReadTriangleObj(kScenes + "/meshes/" + name);
    ASSERT_GT(mesh.num_triangles(), 0) << name;
    StatusOr<Environment> env = Environment::Create(std::nullopt, {{mesh, MeshPose()}});
    EXPECT_TRUE(env.ok()) << name << ": " << env.status().message();
  }
  const SurfaceMesh t = testing_meshes::ReadTriangleObj(kScenes + "/meshes/letter_t.obj");
  EXPECT_NEAR(t.vertices.row(2).maxCoeff() - t.vertices.row(2).minCoeff(), 0.5, 1e-12);
}

TEST(SceneSchema, HelpAndMarkdownListEveryKey) {
  const std::string help = SceneSchemaHelp();
  const std::string markdown = SceneSchemaMarkdown();
  for (const SchemaEntry& e : SceneSchema()) {
    EXPECT_THAT(help, HasSubstr(std::string(e.path) + "  (")) << e.path;
    EXPECT_THAT(markdown, HasSubstr("| `" + std::string(e.path) + "` |")) << e.path;
  }
  EXPECT_THAT(help, HasSubstr("body.material.poisson_ratio  (number)  default: 0.4  (-1, 0.5)"));
  const std::string path = std::string(DEFORMPLAN_BINARY_DIR) + "/scene_reference_test.md";
  ASSERT_TRUE(WriteSceneSchemaMarkdown(path).ok());
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr(markdown));
}

TEST(SceneSchema, RangesIncludeAndExcludeTheirEnds) {
  const SchemaRange open{-1, 0.5, true, true};
  EXPECT_FALSE(open.Contains(-1));
  EXPECT_TRUE(open.Contains(0.4999));
  EXPECT_FALSE(open.Contains(0.5));
  const SchemaRange closed{0, 1, false, false};
  EXPECT_TRUE(closed.Contains(0));
  EXPECT_TRUE(closed.Contains(1));
  EXPECT_EQ(open.ToString(), "(-1, 0.5)");
  const SchemaRange half_line{0, std::numeric_limits<double>::infinity(), false, false};
  EXPECT_EQ(half_line.ToString(), "[0, inf)");
}

}  // namespace
}  // namespace deformplan
