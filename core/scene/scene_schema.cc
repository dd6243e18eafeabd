#include "core/scene/scene_schema.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;
using T = SchemaType;

SchemaRange Any() { return SchemaRange(); }
SchemaRange AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
SchemaRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
SchemaRange Open(double lo, double hi) { return {lo, hi, true, true}; }
SchemaRange OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
// Physical magnitudes get finite ranges, wide for any real scene yet narrow enough that every
// derived quantity (masses, h^-2, squared residuals, stiffness times h^2) stays inside double
// range: a time step of 1e-300 or a gravity of 1e300 is a key's error, not a crash later.
SchemaRange Length() { return Closed(-1e4, 1e4); }         // m: positions, heights.
SchemaRange Angle() { return Closed(-1e3, 1e3); }          // rad: rotation vectors.
SchemaRange Rate() { return Closed(-1e3, 1e3); }           // m/s, rad/s, m/s^2.
SchemaRange Scale() { return Closed(1e-4, 1e4); }          // Scale factors.
SchemaRange Weight() { return Closed(0, 1e8); }            // Objective weights.
SchemaRange Distance() { return OpenClosed(0, 1e3); }      // m, > 0: thresholds.

// A term's weight and its frame keys share their documentation.
constexpr char kWeightDoc[] = "Weight of this term in the objective.";
constexpr char kFrameDoc[] = "Frame index in [0, horizon.frames]; -1 means the last frame.";

const std::vector<SchemaEntry>& Table() {
  static const std::vector<SchemaEntry> table = {
      {"body", T::kObject, nullptr, Any(), nullptr, "", "The deformable body."},
      {"body.mesh", T::kFile, nullptr, Any(), nullptr, "",
       "Surface mesh of the body, any format assimp reads."},
      {"body.scale", T::kNumber, "1", Scale(), nullptr, "", "Uniform scale applied to the mesh."},
      {"body.size", T::kNumber, "0", Closed(0, 1e4), nullptr, "m",
       "If > 0, scale the mesh so its longest bounding-box side has this length (instead of "
       "body.scale)."},
      {"body.tetrahedralization", T::kObject, nullptr, Any(), nullptr, "",
       "How the surface is filled with tetrahedra."},
      {"body.tetrahedralization.method", T::kString, "\"voxel\"", Any(), "voxel|tetgen", "",
       "voxel: robust, works on open or self-intersecting input; tetgen: conforming, needs a "
       "closed manifold."},
      {"body.tetrahedralization.resolution", T::kInteger, "16", Closed(2, 256), nullptr, "",
       "Voxel cells along the longest bounding-box side."},
      {"body.tetrahedralization.tetgen_quality", T::kNumber, "1.414", OpenClosed(1, 10), nullptr,
       "", "TetGen radius-edge ratio bound (its q switch)."},
      {"body.tetrahedralization.tetgen_max_volume", T::kNumber, "0", Closed(0, 1e12), nullptr, "m^3",
       "TetGen maximum tetrahedron volume (its a switch); 0: unbounded."},
      {"body.material", T::kObject, nullptr, Any(), nullptr, "", "Linear-elastic material."},
      {"body.material.youngs_modulus", T::kNumber, "1e5", Closed(1, 1e12), nullptr, "Pa",
       "Young's modulus E."},
      {"body.material.poisson_ratio", T::kNumber, "0.4", Open(-1, 0.5), nullptr, "",
       "Poisson ratio nu."},
      {"body.material.density", T::kNumber, "1000", Closed(1, 1e5), nullptr, "kg/m^3", "Density rho."},
      {"body.num_modes", T::kInteger, "12", Closed(1, 500), nullptr, "",
       "Number of linear deformation modes r (rigid modes excluded)."},
      {"body.modal_derivatives", T::kBool, "true", Any(), nullptr, "",
       "Add modal derivatives to the Euclidean basis of the shape reconstruction."},

      {"environment", T::kObject, nullptr, Any(), nullptr, "", "What the body interacts with."},
      {"environment.ground", T::kObject, nullptr, Any(), nullptr, "",
       "The ground half-space {x : n.x <= height}."},
      {"environment.ground.enabled", T::kBool, "true", Any(), nullptr, "", "Whether there is a ground."},
      {"environment.ground.height", T::kNumber, "0", Length(), nullptr, "m",
       "Offset of the ground plane along its unit normal."},
      {"environment.ground.normal", T::kVector3, "[0, 0, 1]", Rate(), nullptr, "",
       "Up direction of the ground; non-zero, normalized on use."},
      {"environment.obstacles", T::kObjectArray, "[]", Any(), nullptr, "",
       "Static closed obstacle or terrain meshes."},
      {"environment.obstacles[].mesh", T::kFile, nullptr, Any(), nullptr, "",
       "Closed, outward-oriented surface mesh."},
      {"environment.obstacles[].translation", T::kVector3, "[0, 0, 0]", Length(), nullptr, "m",
       "Pose: x = R (scale * x_mesh) + translation."},
      {"environment.obstacles[].rotation", T::kVector3, "[0, 0, 0]", Angle(), nullptr, "rad",
       "Pose rotation as a rotation vector (axis * angle)."},
      {"environment.obstacles[].euler_deg", T::kVector3, "[0, 0, 0]", Closed(-360, 360), nullptr,
       "deg", "Alternative to rotation: angles about x, y, z applied in that order (R = Rz Ry Rx)."},
      {"environment.obstacles[].scale", T::kVector3, "[1, 1, 1]", Scale(), nullptr, "",
       "Per-axis scale of the mesh."},
      {"environment.friction", T::kNumber, "0.7", OpenClosed(0, 100), nullptr, "",
       "Coulomb friction coefficient mu of every contact (> 0: a frictionless cone has no "
       "interior for the contact-force solver)."},
      {"environment.fluid", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "A fluid around the body (swimming): drag replaces free contact forces."},
      {"environment.fluid.density", T::kNumber, "1000", Closed(1e-3, 1e5), nullptr, "kg/m^3",
       "Fluid density."},
      {"environment.fluid.velocity", T::kVector3, "[0, 0, 0]", Rate(), nullptr, "m/s",
       "Uniform fluid velocity."},

      {"gravity", T::kVector3, "[0, 0, -9.81]", Rate(), nullptr, "m/s^2", "Gravitational acceleration."},
      {"horizon", T::kObject, nullptr, Any(), nullptr, "", "The time discretization."},
      {"horizon.frames", T::kInteger, "40", Closed(1, 100000), nullptr, "",
       "Number of time steps T; frames are 0..T."},
      {"horizon.time_step", T::kNumber, "0.025", Closed(1e-5, 1), nullptr, "s", "Time step h."},
      {"initial", T::kObject, nullptr, Any(), nullptr, "",
       "Initial pose p_0 (deformation u_0 = 0, at rest)."},
      {"initial.translation", T::kVector3, "[0, 0, 0]", Length(), nullptr, "m",
       "Centre of mass c_0."},
      {"initial.rotation", T::kVector3, "[0, 0, 0]", Angle(), nullptr, "rad",
       "Rotation vector w_0."},
      {"initial.on_ground", T::kBool, "false", Any(), nullptr, "",
       "Place the body resting on the ground: its translation along the ground normal is set so "
       "that its lowest vertex (undeformed, at initial.rotation) is initial.ground_gap above "
       "the ground; initial.translation then gives only the position in the ground's plane. "
       "Needs environment.ground."},
      {"initial.ground_gap", T::kNumber, "0.001", Closed(0, 1), nullptr, "m",
       "With initial.on_ground: the lowest vertex's height above the ground."},
      {"initial.guess", T::kString, "\"static\"", Any(), "static|ballistic|wave|random", "",
       "Starting trajectory: static holds p_0 in every frame; ballistic puts the rest body on "
       "the free-flight arc whose apex is task.height (value, frame), resting before and after "
       "it (a jump's shape for the optimizer to make physical; needs task.height); wave bends "
       "the body in a travelling wave (initial.wave) and lets the fluid drag move it, head "
       "first toward task.com_target if there is one (a swimming stroke to start from; needs "
       "environment.fluid); random gives every frame after the first its own random pose "
       "(initial.random, drawn from initial.seed; chapter 4.4)."},
      {"initial.seed", T::kInteger, "0", Closed(0, 2147483647), nullptr, "",
       "Seed of every random draw of a run: the random start and the DMP's initial alpha and "
       "beta. The same seed gives the same run, bit for bit, at a fixed thread count."},
      {"initial.random", T::kObject, nullptr, Any(), nullptr, "",
       "The random poses of initial.guess = \"random\": uniform draws, independent per frame."},
      {"initial.random.amplitude", T::kNumber, "0.05", Closed(0, 1), nullptr, "",
       "Expected RMS vertex displacement of a frame's random deformation, as a fraction of "
       "the body size (bounding-box diagonal), shared equally by the modes."},
      {"initial.random.translation", T::kNumber, "0", AtLeast(0), nullptr, "m",
       "Largest random offset of the centre of mass from initial.translation, per axis."},
      {"initial.random.rotation", T::kNumber, "0", Closed(0, 3.14159265358979), nullptr, "rad",
       "Largest random offset of the rotation vector from initial.rotation, per axis."},
      {"initial.wave", T::kObject, nullptr, Any(), nullptr, "",
       "The travelling wave of initial.guess = \"wave\": lateral displacement "
       "A L s sin(2 pi f t - 2 pi s / lambda) at the fraction s of the length L from the head."},
      {"initial.wave.frequency", T::kNumber, "2", Closed(1e-3, 1e3), nullptr, "Hz", "Stroke frequency f."},
      {"initial.wave.amplitude", T::kNumber, "0.1", OpenClosed(0, 1), nullptr, "",
       "Lateral amplitude A at the tail, as a fraction of the body length."},
      {"initial.wave.wavelength", T::kNumber, "1", Closed(1e-2, 1e2), nullptr, "",
       "Wavelength lambda, as a multiple of the body length."},
      {"initial.wave.ramp_time", T::kNumber, "1", OpenClosed(0, 1e4), nullptr, "s",
       "The amplitude eases in from 0 over this time."},

      {"task", T::kObject, nullptr, Any(), nullptr, "", "Task terms C_OBJ; each is optional."},
      {"task.tolerance", T::kNumber, "0.1", Closed(0, 1), nullptr, "",
       "summary.json calls a task term met when its error is at most this fraction of its "
       "error at the static start (p_0 held in every frame: the distance asked)."},
      {"task.com_target", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Centre of mass at a point at one frame."},
      {"task.com_target.point", T::kVector3, nullptr, Length(), nullptr, "m", "Target point."},
      {"task.com_target.frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.com_target.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
      {"task.com_velocity", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Centre-of-mass velocity (c_i - c_{i-1}) / h over a range of frames."},
      {"task.com_velocity.velocity", T::kVector3, nullptr, Rate(), nullptr, "m/s", "Target velocity."},
      {"task.com_velocity.first_frame", T::kInteger, "1", AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.com_velocity.last_frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.com_velocity.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
      {"task.height", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Centre-of-mass height (along -gravity) at one frame, e.g. a jump."},
      {"task.height.value", T::kNumber, nullptr, Length(), nullptr, "m", "Target height."},
      {"task.height.frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.height.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
      {"task.clearance", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Every contact candidate at least `value` away from the world (ground and obstacles) "
       "over a range of frames: the body is airborne there, e.g. a jump's flight."},
      {"task.clearance.value", T::kNumber, nullptr, Distance(), nullptr, "m", "Minimum distance."},
      {"task.clearance.first_frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.clearance.last_frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.clearance.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
      {"task.orientation", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Orientation R(w_i) close to a target over a range of frames (upright: target 0)."},
      {"task.orientation.target", T::kVector3, "[0, 0, 0]", Angle(), nullptr, "rad",
       "Target rotation vector; [0, 0, 0] keeps the rest orientation (upright)."},
      {"task.orientation.first_frame", T::kInteger, "1", AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.orientation.last_frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.orientation.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
      {"task.angular_velocity", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Angular velocity over a range of frames, e.g. rolling."},
      {"task.angular_velocity.vector", T::kVector3, nullptr, Rate(), nullptr, "rad/s",
       "Target angular velocity (world frame)."},
      {"task.angular_velocity.first_frame", T::kInteger, "1", AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.angular_velocity.last_frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
      {"task.angular_velocity.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
      {"task.waypoints", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Centre of mass through points at given frames (navigation)."},
      {"task.waypoints.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
      {"task.waypoints.points", T::kObjectArray, nullptr, Any(), nullptr, "", "The waypoints."},
      {"task.waypoints.points[].point", T::kVector3, nullptr, Length(), nullptr, "m", "Waypoint."},
      {"task.waypoints.points[].frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},

      {"controller", T::kObject, nullptr, Any(), nullptr, "", "The DMP controller D(t; W)."},
      {"controller.periodic", T::kBool, "true", Any(), nullptr, "",
       "Periodic (gaits) or non-periodic (one-shot motions) DMP."},
      {"controller.min_frequency", T::kNumber, "0.2", Closed(1e-3, 1e3), nullptr, "rad/s",
       "Periodic DMP: the lowest start 2 pi / tau of the period multi-start."},
      {"controller.frequency_step", T::kNumber, "0.2", Closed(1e-3, 1e3), nullptr, "rad/s",
       "Periodic DMP: spacing of the multi-start's 2 pi / tau grid (the seed's grid is 0.2, "
       "0.4, ..., 5). A gait faster than the grid's top, e.g. a 2 Hz swimming stroke "
       "(12.6 rad/s), needs a grid that reaches it."},
      {"controller.period_candidates", T::kInteger, "25", Closed(1, 1000), nullptr, "",
       "Periodic DMP: number of multi-start candidates."},
      {"controller.frequency_grid", T::kString, "\"auto\"", Any(), "auto|fixed", "",
       "Periodic DMP: fixed uses min_frequency and frequency_step; auto spaces the "
       "period_candidates evenly from two periods per horizon (4 pi / (T h)) up to the lower "
       "of the body's first modal frequency and a period of four frames (pi / (2 h))."},
      {"controller.excitation", T::kNumber, "0.05", Closed(0, 1), nullptr, "",
       "Size of the initial controller's output weights beta, as the static deformation "
       "(RMS vertex displacement, fraction of the body size) one neuron's draw causes; 0 "
       "keeps the seed's very small random beta. With fit_start = false it is the force that "
       "deforms a static start in the first P-step."},
      {"controller.initial_period", T::kNumber, "0", Closed(0, 1), nullptr, "",
       "Periodic DMP: which candidate of the period grid drives the first P-step of a start "
       "without fit_start, as a position in the grid (0: its first, the longest period; 1: its "
       "last). solver.spread_periods sets it per start."},
      {"controller.fit_start", T::kBool, "false", Any(), nullptr, "",
       "Fit the controller to the starting trajectory's controls in the first W-step (a wave "
       "start's stroke); false: the initial controller (phases 2 pi n / N, random alpha and "
       "beta) drives the first P-step, as in the seed."},
      {"controller.neurons", T::kInteger, "10", Closed(1, 1000), nullptr, "", "Number of neurons N."},

      {"solver", T::kObject, nullptr, Any(), nullptr, "", "The spacetime optimizer."},
      {"solver.method", T::kString, "\"hybrid\"", Any(), "hybrid|lbfgs", "",
       "hybrid: the alternating Q/W/f_E/P scheme; lbfgs: plain L-BFGS on C (baseline)."},
      {"solver.outer_iterations", T::kInteger, "100", Closed(1, 1000000), nullptr, "",
       "Outer iterations of the hybrid optimizer (iterations of L-BFGS)."},
      {"solver.lm_iterations", T::kInteger, "10", Closed(1, 10000), nullptr, "",
       "Levenberg-Marquardt iterations per P-step."},
      {"solver.function_tolerance", T::kNumber, "1e-8", Open(0, 1), nullptr, "",
       "Stop when the relative objective decrease falls below this."},
      {"solver.gradient_tolerance", T::kNumber, "1e-10", Open(0, 1), nullptr, "",
       "Stop when the gradient max-norm falls below this."},
      {"solver.threads", T::kInteger, "0", Closed(0, 1024), nullptr, "",
       "Worker threads; 0: all cores."},
      {"solver.continuation_factor", T::kNumber, "1", OpenClosed(0, 1), nullptr, "",
       "Hybrid: lambda_EOM of the first outer iteration, as a fraction of weights.eom; it "
       "rises geometrically to weights.eom over solver.continuation_iterations (1: off)."},
      {"solver.continuation_iterations", T::kInteger, "0", Closed(0, 1000000), nullptr, "",
       "Hybrid: length of the lambda_EOM ramp in outer iterations (0: off). A body at rest in "
       "a fluid has no drag gradient toward thrust; with the physics relaxed the task first "
       "pulls it along, and the returning lambda_EOM makes it swim instead."},
      {"solver.starts", T::kInteger, "1", Closed(1, 64), nullptr, "",
       "Hybrid: seeded multi-start. K runs with seeds initial.seed + k (the DMP's initial "
       "alpha, beta and the random start) each run solver.start_iterations outer iterations; "
       "the lowest total cost is continued for the rest (1: one run)."},
      {"solver.spread_periods", T::kBool, "false", Any(), nullptr, "",
       "Hybrid, periodic DMP, solver.starts > 1: start k of K also starts its controller at "
       "the period grid's position k / (K - 1) (controller.initial_period), so the starts "
       "differ in their first period as well as in their seed."},
      {"solver.start_iterations", T::kInteger, "5", Closed(1, 1000), nullptr, "",
       "Hybrid: outer iterations of each start of solver.starts before the best is kept."},

      {"weights", T::kObject, nullptr, Any(), nullptr, "", "Weights of the physics terms."},
      {"weights.eom", T::kNumber, "1", OpenClosed(0, 1e8), nullptr, "", "lambda_EOM, physics violation."},
      {"weights.dmp", T::kNumber, "1", OpenClosed(0, 1e8), nullptr, "", "lambda_DMP, controller fit."},
      {"weights.env", T::kNumber, "1", Weight(), nullptr, "",
       "C_ENV, contact integrity: env * sum |f/F|^2 (d/L)^2, d the contact's distance to the "
       "world, F the reference force of weights.eom (M max(|g|, L/t_end^2)), L the body size "
       "(bounding-box diagonal), so the weight means the same at any body size."},
      {"weights.shuffle", T::kNumber, "1", Weight(), nullptr, "",
       "C_SHUFFLE, contact sliding: shuffle * sum |f/F|^2 |slip velocity / (L/t_end)|^2, the "
       "slip velocity the tangential motion of a loaded contact per time step / h."},
      {"weights.collision", T::kNumber, "1", Weight(), nullptr, "",
       "Penetration of static obstacles."},
      {"weights.self_collision", T::kNumber, "1", Weight(), nullptr, "",
       "C_COLL,SELF, self-penetration."},

      {"regularizers", T::kObject, nullptr, Any(), nullptr, "",
       "Small regularizers on the trajectory; 0 turns a term off."},
      {"regularizers.modal_amplitude", T::kNumber, "0", Closed(0, 1e6), nullptr, "",
       "lambda_u: adds lambda_u * |u_i|^2 / (M L^2) for every frame i >= 1 (M total mass, L "
       "bounding-box diagonal; |u|^2 / M is the mass-weighted mean squared modal displacement), "
       "keeping the deformation moderate so a task is met by moving, not by stretching."},
      {"regularizers.modal_velocity", T::kNumber, "0", Closed(0, 1e6), nullptr, "s^2",
       "lambda_du: adds lambda_du * |(u_i - u_{i-1}) / h|^2 / (M L^2) for every frame i >= 1, "
       "damping frame-to-frame jitter of the deformation."},

      {"contact", T::kObject, nullptr, Any(), nullptr, "", "Contact detection."},
      {"contact.distance_threshold", T::kNumber, "0.01", Distance(), nullptr, "m",
       "epsilon1: a vertex this close to the environment becomes a contact."},
      {"contact.force_ratio", T::kNumber, "0.01", Closed(0, 1), nullptr, "",
       "epsilon2: a far contact leaves when |f| < epsilon2 * max |f|."},
      {"contact.collision_margin", T::kNumber, "0.01", Closed(0, 1e3), nullptr, "m",
       "delta: collision penalties start at this distance."},
      {"contact.candidate_spacing", T::kNumber, "0", Closed(0, 1e3), nullptr, "m",
       "Contact candidates: at most one boundary vertex per cube of this side (the one nearest "
       "the cube's centre), so the contact and collision terms cost the same however finely "
       "the body is meshed; 0 makes every boundary vertex a candidate."},
      {"contact.touch_distance", T::kNumber, "0.01", OpenClosed(0, 1e3), nullptr, "m",
       "The f_E-step gives zero force to a contact farther than this from the environment "
       "(measured where its force acts). At 0.002 it left the tiny hovering-start test "
       "unsupported (rigid residual ratio 0.87), so it is where the touch distance starts; "
       "contact.final_touch_distance below it narrows it over the run."},
      {"contact.final_touch_distance", T::kNumber, "0.01", OpenClosed(0, 1e3), nullptr, "m",
       "Below contact.touch_distance, the touch distance narrows geometrically to this over "
       "contact.touch_iterations outer iterations, and a closing f_E-step at it solves the "
       "forces of the final trajectory, so loaded contacts end within it of the environment. "
       "At or above contact.touch_distance (the default): no narrowing. The letter T scenes "
       "use 0.0015; on the round ball it lost the ground's support."},
      {"contact.touch_iterations", T::kInteger, "20", Closed(0, 1000000), nullptr, "",
       "Outer iterations of the touch distance's narrowing (0: the final distance at once)."},

      {"planar", T::kOptionalObject, nullptr, Any(), nullptr, "",
       "Restrict the motion to a vertical plane (2D problems)."},
      {"planar.normal", T::kVector3, nullptr, Rate(), nullptr, "",
       "Normal of the plane of motion; perpendicular to gravity."},
  };
  return table;
}

const char* TypeName(SchemaType type) {
  switch (type) {
    case T::kObject: return "object";
    case T::kOptionalObject: return "optional object";
    case T::kObjectArray: return "array of objects";
    case T::kBool: return "bool";
    case T::kInteger: return "integer";
    case T::kNumber: return "number";
    case T::kString: return "string";
    case T::kFile: return "file path";
    case T::kVector3: return "[x, y, z]";
  }
  LOG(FATAL) << "unhandled SchemaType " << static_cast<int>(type);
  return "";
}

// "range (-1, 0.5)", "one of voxel|tetgen" or "" for an entry.
std::string Constraint(const SchemaEntry& e) {
  if (e.type == T::kString) return std::string("one of ") + e.choices;
  if (e.type != T::kInteger && e.type != T::kNumber && e.type != T::kVector3) return "";
  if (std::isinf(e.range.lo) && std::isinf(e.range.hi)) return "";
  return e.range.ToString();
}

// The default column of the markdown reference.
std::string Default(const SchemaEntry& e) {
  if (e.default_value) return std::string("`") + e.default_value + "`";
  if (e.type == T::kObject) return "";
  if (e.type == T::kOptionalObject) return "optional";
  return "required";
}

// The entries directly under `prefix` ("" for the root, "environment.obstacles[]" for array
// elements), with their last path component.
std::vector<std::pair<std::string, const SchemaEntry*>> Children(const std::string& prefix) {
  std::vector<std::pair<std::string, const SchemaEntry*>> children;
  const std::string head = prefix.empty() ? "" : prefix + ".";
  for (const SchemaEntry& e : Table()) {
    const std::string path = e.path;
    if (path.size() <= head.size() || path.compare(0, head.size(), head) != 0) continue;
    const std::string rest = path.substr(head.size());
    if (rest.find('.') == std::string::npos) children.emplace_back(rest, &e);
  }
  return children;
}

Status BadValue(const std::string& where, const Json& value, const std::string& expected) {
  return Status::Error(where + " = " + value.dump() + ": expected " + expected);
}

Status CheckNumber(const SchemaEntry& e, const std::string& where, const Json& value) {
  const double x = value.get<double>();
  if (!std::isfinite(x) || !e.range.Contains(x)) {
    return BadValue(where, value, "a value in " + e.range.ToString());
  }
  return Status::Ok();
}

Status ValidateObject(Json* object, const std::string& schema_prefix,
                      const std::string& display_prefix, const std::string& base_dir);

// Validates one present value; may rewrite it (resolved file paths, filled groups).
Status ValidateValue(const SchemaEntry& e, const std::string& where, Json* value,
                     const std::string& base_dir) {
  switch (e.type) {
    case T::kObject:
    case T::kOptionalObject:
      if (!value->is_object()) return BadValue(where, *value, "an object");
      return ValidateObject(value, e.path, where, base_dir);
    case T::kObjectArray: {
      if (!value->is_array()) return BadValue(where, *value, "an array of objects");
      for (size_t i = 0; i < value->size(); ++i) {
        const std::string element = where + "[" + std::to_string(i) + "]";
        Json& item = (*value)[i];
        if (!item.is_object()) return BadValue(element, item, "an object");
        const Status status = ValidateObject(&item, std::string(e.path) + "[]", element, base_dir);
        if (!status.ok()) return status;
      }
      return Status::Ok();
    }
    case T::kBool:
      if (!value->is_boolean()) return BadValue(where, *value, "true or false");
      return Status::Ok();
    case T::kInteger: {
      if (!value->is_number_integer()) return BadValue(where, *value, "an integer");
      // Integers become `int`: a larger value would wrap around (frame 4294967297 acting as 1).
      const double x = value->get<double>();
      if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
        return BadValue(where, *value, "an integer in the 32-bit range");
      return CheckNumber(e, where, *value);
    }
    case T::kNumber:
      if (!value->is_number()) return BadValue(where, *value, "a number");
      return CheckNumber(e, where, *value);
    case T::kString: {
      if (!value->is_string()) return BadValue(where, *value, std::string("one of ") + e.choices);
      const std::string choices = std::string("|") + e.choices + "|";
      if (choices.find("|" + value->get<std::string>() + "|") == std::string::npos) {
        return BadValue(where, *value, std::string("one of ") + e.choices);
      }
      return Status::Ok();
    }
    case T::kFile: {
      if (!value->is_string()) return BadValue(where, *value, "a file path");
      std::filesystem::path path = value->get<std::string>();
      if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
      path = path.lexically_normal();
      std::error_code error;
      if (!std::filesystem::is_regular_file(path, error)) {
        return Status::Error(where + " = " + value->dump() + ": no such file '" + path.string() +
                             "'");
      }
      *value = path.string();
      return Status::Ok();
    }
    case T::kVector3: {
      if (!value->is_array() || value->size() != 3 ||
          !std::all_of(value->begin(), value->end(), [](const Json& c) { return c.is_number(); })) {
        return BadValue(where, *value, "an array of 3 numbers");
      }
      for (const Json& component : *value) {
        const double x = component.get<double>();
        if (!std::isfinite(x) || !e.range.Contains(x)) {
          return BadValue(where, *value, "components in " + e.range.ToString());
        }
      }
      return Status::Ok();
    }
  }
  LOG(FATAL) << "unhandled SchemaType " << static_cast<int>(e.type);
  return Status::Ok();
}

Status ValidateObject(Json* object, const std::string& schema_prefix,
                      const std::string& display_prefix, const std::string& base_dir) {
  const auto children = Children(schema_prefix);
  const std::string head = display_prefix.empty() ? "" : display_prefix + ".";
  for (const auto& item : object->items()) {
    const bool known = std::any_of(children.begin(), children.end(),
                                   [&](const auto& child) { return child.first == item.key(); });
    if (!known) {
      std::string allowed;
      for (const auto& child : children) allowed += (allowed.empty() ? "" : ", ") + child.first;
      return Status::Error("unknown key '" + head + item.key() + "' (allowed here: " + allowed +
                           ")");
    }
  }
  for (const auto& [name, entry] : children) {
    const std::string where = head + name;
    if (!object->contains(name)) {
      if (entry->type == T::kOptionalObject) continue;
      if (entry->type == T::kObject) {
        (*object)[name] = Json::object();
      } else if (entry->default_value == nullptr) {
        return Status::Error("missing required key '" + where + "'");
      } else {
        (*object)[name] = Json::parse(entry->default_value);
      }
    }
    const Status status = ValidateValue(*entry, where, &(*object)[name], base_dir);
    if (!status.ok()) return status;
  }
  return Status::Ok();
}

}  // namespace

bool SchemaRange::Contains(double value) const {
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  return above && below;
}

std::string SchemaRange::ToString() const {
  auto number = [](double x) {
    if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
    std::ostringstream out;
    out << x;
    return out.str();
  };
  return std::string(lo_open || std::isinf(lo) ? "(" : "[") + number(lo) + ", " + number(hi) +
         (hi_open || std::isinf(hi) ? ")" : "]");
}

const std::vector<SchemaEntry>& SceneSchema() { return Table(); }

std::string SceneSchemaHelp() {
  std::ostringstream out;
  out << "deformplan scene file (JSON). Unknown keys are errors; missing keys take their "
         "defaults;\nrelative paths are relative to the scene file's folder.\n\n";
  for (const SchemaEntry& e : Table()) {
    out << e.path << "  (" << TypeName(e.type);
    if (*e.unit) out << ", " << e.unit;
    out << ")";
    if (e.default_value) {
      out << "  default: " << e.default_value;
    } else if (e.type != T::kObject) {
      out << "  " << (e.type == T::kOptionalObject ? "optional" : "required");
    }
    const std::string constraint = Constraint(e);
    if (!constraint.empty()) out << "  " << constraint;
    out << "\n    " << e.doc << "\n";
  }
  return out.str();
}

std::string SceneSchemaMarkdown() {
  std::ostringstream out;
  out << "| key | type | unit | default | allowed | meaning |\n"
      << "|---|---|---|---|---|---|\n";
  for (const SchemaEntry& e : Table()) {
    std::string constraint = Constraint(e);
    // A '|' inside a cell would end it.
    for (size_t at = constraint.find('|'); at != std::string::npos; at = constraint.find('|', at + 2)) {
      constraint.replace(at, 1, "\\|");
    }
    out << "| `" << e.path << "` | " << TypeName(e.type) << " | " << e.unit << " | "
        << Default(e) << " | " << constraint << " | "
        << e.doc << " |\n";
  }
  return out.str();
}

Status WriteSceneSchemaMarkdown(const std::string& path) {
  std::ofstream file(path);
  file << "# Scene file reference\n\nGenerated from the schema in `core/scene/scene_schema.cc`.\n\n"
       << SceneSchemaMarkdown();
  file.close();
  if (!file) return Status::Error("cannot write the scene reference to '" + path + "'");
  return Status::Ok();
}

Status ValidateAndFillScene(Json* document, const std::string& base_dir) {
  if (!document->is_object()) return BadValue("(scene root)", *document, "an object");
  return ValidateObject(document, "", "", base_dir);
}

}  // namespace deformplan
