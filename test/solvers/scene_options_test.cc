// The scene → options translation, and the promise behind it: every value the schema accepts
// builds options and a plan that the solvers accept, and every value just outside a range is
// rejected naming its key (so no rejection ever names an internal struct).
#include "solvers/scene_options.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/body/precompute.h"
#include "core/scene/scene.h"
#include "core/scene/scene_schema.h"
#include "solvers/initial_guess.h"
#include "solvers/plan_objective.h"
#include "solvers/scene_body.h"
#include "solvers/scene_plan.h"
#include "test/testing/procedural_surfaces.h"

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;
using ::testing::HasSubstr;

const std::string kMesh = DEFORMPLAN_SOURCE_DIR "/scenes/meshes/letter_t.obj";

// A 0.4 × 0.2 × 0.2 m box body with three modes: small enough to build hundreds of plans.
const Body& TinyBody() {
  static const Body body = [] {
    PrecomputeOptions options;
    options.tetrahedralize.voxel.resolution = 4;
    options.modes.num_modes = 3;
    options.modal_derivatives = false;
    options.cubature = false;
    StatusOr<Body> b = PrecomputeFromSurface(
        testing_util::MakeBoxSurface(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.4, 0.2, 0.2)),
        options, nullptr);
    CHECK(b.ok()) << b.status().message();
    return std::move(b).value();
  }();
  return body;
}

// The JSON node at a schema path ("a.b[].c"), creating groups and one array element on the way.
Json* NodeAt(Json* doc, const std::string& path) {
  Json* node = doc;
  size_t begin = 0;
  while (begin <= path.size()) {
    size_t end = path.find('.', begin);
    if (end == std::string::npos) end = path.size();
    std::string part = path.substr(begin, end - begin);
    const bool element = part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0;
    if (element) part.resize(part.size() - 2);
    node = &(*node)[part];
    if (element) {
      if (!node->is_array() || node->empty()) *node = Json::array({Json::object()});
      node = &(*node)[0];
    }
    begin = end + 1;
  }
  return node;
}

// A valid value for a required key (no schema default) so that its group can exist.
Json RequiredValue(const SchemaEntry& e) {
  const std::string path = e.path;
  if (e.type == SchemaType::kFile) return kMesh;
  if (path == "planar.normal") return Json::array({0, 1, 0});
  if (path == "task.height.value") return 1.0;
  if (e.type == SchemaType::kVector3) return Json::array({0.1, 0, 0});
  if (e.type == SchemaType::kInteger) return e.range.Contains(1) ? 1 : 0;
  return e.range.Contains(0.05) ? 0.05 : e.range.lo + 1;
}

bool Within(const std::string& path, const std::string& group) {
  return path.rfind(group + ".", 0) == 0;
}

std::string Parent(const std::string& path) { return path.substr(0, path.rfind('.')); }

bool IsOptionalGroup(const std::string& path) {
  for (const SchemaEntry& e : SceneSchema())
    if (path == e.path) return e.type == SchemaType::kOptionalObject;
  return path.size() > 2 && path.compare(path.size() - 2, 2, "[]") == 0;
}

// The smallest scene with `key`'s group present: the body mesh, and every required key of the
// optional groups and arrays on the way to `key`; a fluid scene has no ground.
Json SceneWith(const std::string& key) {
  Json doc = {{"body", {{"mesh", kMesh}}}};
  for (const SchemaEntry& e : SceneSchema()) {
    if (e.default_value != nullptr || e.type == SchemaType::kObject ||
        e.type == SchemaType::kOptionalObject || e.type == SchemaType::kObjectArray)
      continue;
    const std::string path = e.path;
    const std::string group = path.substr(0, path.rfind('.'));
    // The groups holding `key`, and the required members of an optional group that `key`
    // itself sits in (task.waypoints.weight needs task.waypoints.points).
    const bool on_the_way =
        Within(key, group) || (IsOptionalGroup(Parent(key)) && Within(path, Parent(key)));
    if (group == "body" || on_the_way) *NodeAt(&doc, path) = RequiredValue(e);
  }
  if (Within(key, "environment.fluid")) {
    *NodeAt(&doc, "environment.ground.enabled") = false;  // A scene has a ground or a fluid.
    *NodeAt(&doc, "environment.fluid.density") = 1000;
  }
  return doc;
}

// Allowed values at the ends of a range (the bound itself, or the next value inside an open
// bound); infinite ends are skipped.
std::vector<double> AllowedExtremes(const SchemaEntry& e) {
  const bool integer = e.type == SchemaType::kInteger;
  std::vector<double> values;
  if (std::isfinite(e.range.lo))
    values.push_back(!e.range.lo_open ? e.range.lo
                                      : integer ? e.range.lo + 1
                                                : e.range.lo + std::max(1.0, std::abs(e.range.lo)) * 1e-9);
  if (std::isfinite(e.range.hi))
    values.push_back(!e.range.hi_open ? e.range.hi
                                      : integer ? e.range.hi - 1
                                                : e.range.hi - std::max(1.0, std::abs(e.range.hi)) * 1e-9);
  return values;
}

std::vector<double> RejectedNeighbours(const SchemaEntry& e) {
  const bool integer = e.type == SchemaType::kInteger;
  const auto step = [&](double bound) { return integer ? 1.0 : std::max(1.0, std::abs(bound)) * 1e-6; };
  std::vector<double> values;
  if (std::isfinite(e.range.lo)) values.push_back(e.range.lo_open ? e.range.lo : e.range.lo - step(e.range.lo));
  if (std::isfinite(e.range.hi)) values.push_back(e.range.hi_open ? e.range.hi : e.range.hi + step(e.range.hi));
  return values;
}

bool IsNumeric(const SchemaEntry& e) {
  return e.type == SchemaType::kNumber || e.type == SchemaType::kInteger ||
         e.type == SchemaType::kVector3;
}

Json Value(const SchemaEntry& e, double x) {
  if (e.type == SchemaType::kVector3) return Json::array({x, x, x});
  if (e.type == SchemaType::kInteger) return static_cast<long long>(x);
  return x;
}

// The key as messages spell it: array elements get their index.
std::string Spelled(const std::string& path) {
  std::string spelled = path;
  for (size_t at; (at = spelled.find("[]")) != std::string::npos;) spelled.replace(at, 2, "[0]");
  return spelled;
}

TEST(SceneOptions, EveryExtremeAllowedValueBuildsValidOptionsAPlanAndAFiniteStart) {
  int checked = 0;
  std::vector<std::string> refused;
  for (const SchemaEntry& e : SceneSchema()) {
    if (!IsNumeric(e)) continue;
    for (const double x : AllowedExtremes(e)) {
      Json doc = SceneWith(e.path);
      *NodeAt(&doc, e.path) = Value(e, x);
      SCOPED_TRACE(std::string(e.path) + " = " + Value(e, x).dump());
      StatusOr<Scene> scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "walk");
      if (!scene.ok()) {
        // Only a rule between keys may refuse an in-range value, and it must name a key.
        EXPECT_THAT(scene.status().message(), HasSubstr(" = ")) << scene.status().message();
        refused.push_back(scene.status().message());
        continue;
      }
      std::string why;
      EXPECT_TRUE(HybridOptionsFromScene(scene.value()).IsValid(&why)) << why;
      EXPECT_TRUE(LbfgsOptionsFromScene(scene.value()).IsValid(&why)) << why;
      EXPECT_TRUE(PrecomputeOptionsFromScene(scene.value().body).IsValid(&why)) << why;
      StatusOr<std::unique_ptr<ScenePlan>> plan =
          BuildScenePlan(scene.value(), TinyBody(), ModelKind::kRotationStrain, ImportObstacleMesh);
      ASSERT_TRUE(plan.ok()) << plan.status().message();
      // The range holds for every derived quantity: the objective at the scene's start is
      // finite (the optimizers refuse to start otherwise). Long horizons cost time, not range.
      if (plan.value()->plan.num_frames > 1000) {
        ++checked;
        continue;
      }
      StatusOr<Trajectory> start = SceneGuess(scene.value().initial, plan.value()->plan);
      ASSERT_TRUE(start.ok()) << start.status().message();
      const Status finite = CheckStartIsFinite(plan.value()->plan, start.value());
      EXPECT_TRUE(finite.ok()) << finite.message();
      ++checked;
    }
  }
  EXPECT_GT(checked, 60);
  for (const std::string& why : refused) std::cout << "refused by a rule between keys: " << why << "\n";
  EXPECT_LE(refused.size(), 3u);
}

TEST(SceneOptions, EveryValueJustOutsideARangeIsRejectedNamingItsKey) {
  int checked = 0;
  for (const SchemaEntry& e : SceneSchema()) {
    if (!IsNumeric(e)) continue;
    for (const double x : RejectedNeighbours(e)) {
      Json doc = SceneWith(e.path);
      *NodeAt(&doc, e.path) = Value(e, x);
      SCOPED_TRACE(std::string(e.path) + " = " + Value(e, x).dump());
      StatusOr<Scene> scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "walk");
      ASSERT_FALSE(scene.ok());
      EXPECT_THAT(scene.status().message(), HasSubstr(Spelled(e.path)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 60);
}

TEST(SceneOptions, OptionsCarryTheSceneValues) {
  Json doc = SceneWith("solver");
  doc["solver"] = {{"outer_iterations", 7}, {"lm_iterations", 3}, {"threads", 1},
                   {"function_tolerance", 1e-5}, {"gradient_tolerance", 1e-7},
                   {"continuation_factor", 0.02}, {"continuation_iterations", 9},
                   {"starts", 3}, {"start_iterations", 4}, {"spread_periods", true}};
  doc["controller"] = {{"min_frequency", 1.5}, {"frequency_step", 0.5}, {"period_candidates", 4},
                       {"frequency_grid", "fixed"}, {"excitation", 0.3}, {"fit_start", true},
                       {"initial_period", 0.25}, {"grid_ceiling", "resolution"}};
  doc["initial"] = {{"seed", 11}};
  doc["body"]["num_modes"] = 5;
  doc["body"]["material"] = {{"youngs_modulus", 2e5}};
  StatusOr<Scene> scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "values");
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  const HybridOptions hybrid = HybridOptionsFromScene(scene.value());
  EXPECT_EQ(hybrid.outer_iterations, 7);
  EXPECT_EQ(hybrid.lm.max_iterations, 3);
  EXPECT_EQ(hybrid.lm.num_threads, 1);
  EXPECT_EQ(hybrid.lm.function_tolerance, 1e-5);
  EXPECT_EQ(hybrid.lm.gradient_tolerance, 1e-7);
  EXPECT_EQ(hybrid.continuation_factor, 0.02);
  EXPECT_EQ(hybrid.continuation_iterations, 9);
  EXPECT_EQ(hybrid.controller.multistart.min_frequency, 1.5);
  EXPECT_EQ(hybrid.controller.multistart.frequency_step, 0.5);
  EXPECT_EQ(hybrid.controller.multistart.num_candidates, 4);
  EXPECT_FALSE(hybrid.controller.automatic_grid);
  EXPECT_TRUE(hybrid.controller.grid_to_resolution);
  EXPECT_EQ(hybrid.controller.excitation, 0.3);
  EXPECT_TRUE(hybrid.controller.fit_start);
  EXPECT_EQ(hybrid.controller.multistart.initial_position, 0.25);
  EXPECT_EQ(hybrid.controller.init.seed, 11u);
  const SeededMultiStartOptions multistart = SeededMultiStartOptionsFromScene(scene.value());
  EXPECT_EQ(multistart.starts, 3);
  EXPECT_EQ(multistart.probe_iterations, 4);
  EXPECT_TRUE(multistart.spread_periods);
  const LbfgsBaselineOptions lbfgs = LbfgsOptionsFromScene(scene.value());
  EXPECT_EQ(lbfgs.num_threads, 1);
  EXPECT_EQ(lbfgs.lbfgs.function_tolerance, 1e-5);
  const PrecomputeOptions precompute = PrecomputeOptionsFromScene(scene.value().body);
  EXPECT_EQ(precompute.modes.num_modes, 5);
  EXPECT_EQ(precompute.material.youngs_modulus, 2e5);
}

TEST(SceneOptions, ZeroThreadsMeansEveryCore) {
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_EQ(ResolveThreads(0), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  EXPECT_EQ(ResolveThreads(3), 3);
}

TEST(SceneOptions, PlanTakesTheScenesContactAndFrictionValues) {
  Json doc = SceneWith("contact");
  doc["environment"] = {{"friction", 0.3}};
  doc["contact"] = {{"collision_margin", 0.02}, {"distance_threshold", 0.004}};
  StatusOr<Scene> scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "contact");
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  StatusOr<std::unique_ptr<ScenePlan>> plan =
      BuildScenePlan(scene.value(), TinyBody(), ModelKind::kRotationStrain, ImportObstacleMesh);
  ASSERT_TRUE(plan.ok()) << plan.status().message();
  EXPECT_EQ(plan.value()->plan.friction, 0.3);
  EXPECT_EQ(plan.value()->plan.collision_margin, 0.02);
  EXPECT_EQ(plan.value()->plan.contact_set.distance_threshold, 0.004);
}

// contact.candidate_spacing thins the candidates (every boundary vertex by default) to one
// per cube of that side; a spacing larger than the body leaves one.
TEST(SceneOptions, CandidateSpacingThinsTheContactCandidates) {
  std::vector<size_t> counts;
  for (const double spacing : {0.0, 0.25, 10.0}) {  // TinyBody: 0.1 m voxels.
    Json doc = SceneWith("contact");
    doc["contact"] = {{"candidate_spacing", spacing}};
    StatusOr<Scene> scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "contact");
    ASSERT_TRUE(scene.ok()) << scene.status().message();
    StatusOr<std::unique_ptr<ScenePlan>> plan =
        BuildScenePlan(scene.value(), TinyBody(), ModelKind::kRotationStrain, ImportObstacleMesh);
    ASSERT_TRUE(plan.ok()) << plan.status().message();
    counts.push_back(plan.value()->plan.contact_candidates.size());
  }
  EXPECT_GT(counts[0], counts[1]);
  EXPECT_GT(counts[1], 1u);
  EXPECT_EQ(counts[2], 1u);
}

TEST(SceneOptions, ABodyStartingInsideTheGroundIsNamedWithItsDepth) {
  Json doc = SceneWith("initial");
  // TinyBody is about 0.2 m high around its centre of mass: clear at z = 0.2, 0.2 m deep at -0.1.
  for (const double z : {0.2, -0.1}) {
    doc["initial"] = {{"translation", {0, 0, z}}};
    StatusOr<Scene> scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "s.json");
    ASSERT_TRUE(scene.ok()) << scene.status().message();
    StatusOr<std::unique_ptr<ScenePlan>> plan =
        BuildScenePlan(scene.value(), TinyBody(), ModelKind::kRotationStrain, ImportObstacleMesh);
    ASSERT_TRUE(plan.ok()) << plan.status().message();
    const std::string warning = StartPenetrationWarning(scene.value(), plan.value()->plan);
    if (z > 0) {
      EXPECT_EQ(warning, "");
    } else {
      EXPECT_THAT(warning, HasSubstr("initial.translation = [0, 0, -0.1]: the body starts 0.2"));
      EXPECT_THAT(warning, HasSubstr("m inside the ground or an obstacle (vertex "));
    }
  }
}

TEST(SceneOverrides, ReplaceTheFileValueAndNameTheOriginWhenRejected) {
  const Json doc = SceneWith("solver");
  StatusOr<Scene> scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "f",
                                     {{"solver.outer_iterations", "12", "--outer_iterations"}});
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  EXPECT_EQ(scene.value().solver.outer_iterations, 12);
  scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "f",
                     {{"solver.outer_iterations", "0", "--outer_iterations"}});
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("--outer_iterations"));
  EXPECT_THAT(scene.status().message(), HasSubstr("solver.outer_iterations"));
  scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "f",
                     {{"solver.method", "\"newton\"", "--solver"}});
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("--solver"));
  scene = ParseScene(doc.dump(), DEFORMPLAN_SOURCE_DIR, "f", {{"solver", "1", "--x"}});
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("not a scene value key"));
}

}  // namespace
}  // namespace deformplan
