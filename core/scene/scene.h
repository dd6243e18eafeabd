// A scene: everything one spacetime optimization needs to know, loaded from a JSON scene file
// (schema in core/scene/scene_schema.h). A plain value; treat it as immutable once loaded.
#ifndef DEFORMPLAN_CORE_SCENE_SCENE_H_
#define DEFORMPLAN_CORE_SCENE_SCENE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/world/contact_set.h"
#include "core/world/environment.h"
#include "core/fem/fem.h"
#include "core/mesh/cube_split.h"
#include "core/base/status.h"

namespace deformplan {

enum class TetrahedralizationMethod {
  kVoxel,   // Voxel grid with an inside test; robust to open or self-intersecting input.
  kTetGen,  // TetGen; conforming, needs a closed manifold without self-intersections.
};

struct TetrahedralizationSettings {
  TetrahedralizationMethod method;
  int resolution;             // Voxel cells along the longest bounding-box side, [2, 256].
  CubeSplit cell_split;       // How the voxel path cuts each cell into tets.
  double tetgen_quality;   // TetGen radius-edge bound (q switch), (1, 10].
  double tetgen_max_volume;  // TetGen max tet volume (a switch), m³; 0 = unbounded.
};

struct BodySettings {
  std::string mesh;   // Surface mesh file, resolved against the scene's folder.
  double scale;  // Uniform factor applied to the mesh; > 0.
  double size;   // If > 0: longest bounding-box side after scaling, m (replaces scale).
  TetrahedralizationSettings tetrahedralization;
  Material material;               // E (Pa), ν, ρ (kg/m³).
  int num_modes;              // Linear modes r, rigid modes excluded.
  bool modal_derivatives;   // Enrich the Euclidean basis with modal derivatives.
};

struct ObstacleSettings {
  std::string mesh;  // Closed, outward mesh file, resolved against the scene's folder.
  MeshPose pose;     // Euler angles in the file are converted to pose.rotation at load.
};

struct FluidSettings {
  double density;                             // kg/m³.
  Eigen::Vector3d velocity;  // Uniform flow, m/s.
};

struct EnvironmentSettings {
  std::optional<GroundPlane> ground;  // Absent when ground.enabled is false.
  std::vector<ObstacleSettings> obstacles;
  double friction;               // Coulomb μ ≥ 0.
  std::optional<FluidSettings> fluid;  // Present for swimming scenes (then no ground).
};

struct HorizonSettings {
  int num_frames;     // T time steps; frames are i = 0..T.
  double time_step;  // h, s.
};

// p_0 = (u_0 = 0, c_0, w_0); the body starts at rest (p_{-1} = p_0).
// The trajectory the optimizer starts from.
enum class InitialGuess {
  kStatic,     // p_0 held in every frame.
  kBallistic,  // The rest body on a free-flight arc through the height task (see solvers/initial_guess.h).
  kWave,       // A travelling bending wave, drifting as the drag makes it (see solvers/wave_guess.h).
  kRandom,     // A different random pose at every frame (see solvers/random_guess.h).
};
// The wave of InitialGuess::kWave.
struct WaveSettings {
  double frequency;   // Hz.
  double amplitude;   // Lateral amplitude at the tail, fraction of the body length.
  double wavelength;  // Multiple of the body length.
  double ramp_time;   // s: the amplitude eases in over [0, ramp_time].
};
// The random poses of InitialGuess::kRandom.
struct RandomPoseSettings {
  double amplitude;    // RMS vertex displacement per frame, fraction of the body size.
  double translation;  // Largest random offset of c per axis, m.
  double rotation;     // Largest random offset of w per axis, rad.
};
struct InitialPose {
  Eigen::Vector3d translation;  // c_0, centre of mass, m.
  Eigen::Vector3d rotation;     // w_0, rotation vector, rad.
  // Resting on the ground: c_0's component along the ground normal is replaced, once the body
  // is built, so that the lowest vertex is ground_gap (m) above the ground.
  bool on_ground;
  double ground_gap;
  InitialGuess guess;
  WaveSettings wave;
  RandomPoseSettings random;
  // Seeds every random draw of a run: the random start and the DMP's initial α, β.
  std::uint32_t seed;
};

// Frame indices below are resolved: 0 ≤ frame ≤ num_frames (the file's −1 is the last frame).
struct FrameRange {
  int first;
  int last;  // Inclusive; first ≤ last.
};

struct ComTargetTerm {  // weight · |c_frame − point|².
  Eigen::Vector3d point;  // m.
  int frame;
  double weight;
};
struct ComVelocityTerm {  // weight · Σ_{i∈frames} |(c_i − c_{i−1})/h − velocity|².
  Eigen::Vector3d velocity;  // m/s.
  FrameRange frames;         // first ≥ 1 (needs c_{i−1}) — enforced at load.
  double weight;
};
struct HeightTerm {  // weight · (ĝ_up · c_frame − height)², ĝ_up = −gravity / |gravity|.
  double height;  // m.
  int frame;
  double weight;
};
// weight · Σ_{i∈frames} Σ_{j∈candidates} max(0, clearance − d(v_j(p_i)))², d the signed
// distance to the world: the whole body airborne over a range of frames (a jump's flight), not
// just its centre of mass raised (which a soft body can do by stretching with its base on the
// ground).
struct ClearanceTerm {
  double clearance;  // m, > 0.
  FrameRange frames;
  double weight;
};
struct OrientationTerm {  // weight · Σ_{i∈frames} |R(w_i) − R(target)|²_F.
  Eigen::Vector3d target;  // Rotation vector, rad; 0 = upright.
  FrameRange frames;
  double weight;
};
struct AngularVelocityTerm {  // weight · Σ_{i∈frames} |ω_i − angular_velocity|².
  Eigen::Vector3d angular_velocity;  // World frame, rad/s.
  FrameRange frames;                 // first ≥ 1.
  double weight;
};
struct Waypoint {
  Eigen::Vector3d point;  // m.
  int frame;
};
struct WaypointsTerm {  // weight · Σ_k |c_{frame_k} − point_k|².
  std::vector<Waypoint> points;
  double weight;
};

// C_OBJ: every term is optional.
struct TaskSettings {
  // A term is met when its error is at most tolerance × its error at the static start (p_0
  // held): the distance asked (solvers/task_verdict.h).
  double tolerance;
  std::optional<ComTargetTerm> com_target;
  std::optional<ComVelocityTerm> com_velocity;
  std::optional<HeightTerm> height;
  std::optional<ClearanceTerm> clearance;
  std::optional<OrientationTerm> orientation;
  std::optional<AngularVelocityTerm> angular_velocity;
  std::optional<WaypointsTerm> waypoints;
};

struct ControllerSettings {
  bool periodic;  // Eq. 4.9 (periodic) or 4.10 (non-periodic) DMP.
  int num_neurons;  // N.
  // Periodic: the W-step's period multi-start, 2π/τ = min_frequency + k frequency_step (rad/s),
  // k = 0 … period_candidates − 1.
  double min_frequency;
  double frequency_step;
  int period_candidates;
  // Periodic: the grid from the body and the horizon instead of min_frequency and
  // frequency_step (solvers/controller_step.h).
  bool automatic_grid;
  // Automatic grid: up to a period of four frames, not the first mode (controller.grid_ceiling
  // "resolution"; solvers/controller_step.h).
  bool grid_to_resolution;
  // The initial W's β as a fraction of the body size: the static deformation each output's
  // draw would cause (0: the seed's "very small" β of DmpInitOptions).
  double excitation;
  // Fit W to the starting trajectory's controls in the first W-step (false: the initial W
  // drives the first P-step, the seed's order).
  bool fit_start;
  // Periodic: the period grid's position, in [0, 1], of the candidate that drives the first
  // P-step (solvers/period_multistart.h, initial_position).
  double initial_period;
};

enum class SolverMethod {
  kHybrid,  // Alternating Q / W / f_E / P steps (Algorithm 7; docs/method.md §5).
  kLbfgs,   // Plain L-BFGS on the whole objective (baseline).
};

struct SolverSettings {
  SolverMethod method;
  int outer_iterations;
  int lm_iterations;  // Levenberg–Marquardt iterations per P-step.
  double function_tolerance;
  double gradient_tolerance;
  int threads;  // 0 = all cores.
  // Continuation on λ_EOM (solvers/hybrid_optimizer.h): the first continuation_iterations
  // outer iterations ramp λ_EOM geometrically from continuation_factor · λ_EOM.
  double continuation_factor;
  int continuation_iterations;
  // Seeded multi-start (solvers/seeded_multistart.h): `starts` runs of start_iterations outer
  // iterations with seeds initial.seed + k; the lowest cost is continued (starts 1: off).
  int starts;
  int start_iterations;
  // Start k of K also begins at the period grid's position k / (K − 1).
  bool spread_periods;
};

struct PhysicsWeights {
  double eom;             // λ_EOM.
  double dmp;             // λ_DMP.
  double env;             // C_ENV.
  double shuffle;         // C_SHUFFLE.
  double collision;       // Static-obstacle penetration.
  double self_collision;  // C_COLL,SELF.
};

// Regularizers (each ≥ 0; 0 = off), unit-free: |u|² is measured in units of M L² (total mass
// times body size squared), the mass-weighted mean squared modal displacement over L².
struct RegularizerWeights {
  double modal_amplitude;  // λ_u: λ_u Σ_{i≥1} |u_i|² / (M L²).
  double modal_velocity;   // λ_du, s²: λ_du Σ_{i≥1} |(u_i − u_{i−1})/h|² / (M L²).
};

struct ContactSettings {
  ContactSetOptions contact_set;   // ε1 (m), ε2.
  double collision_margin;  // δ, m.
  double candidate_spacing;  // m: contact candidates thinned to one per cube; 0 = all.
  double touch_distance;    // m: contacts farther away carry no force (docs/method.md §5.3).
  // The touch distance's ramp down to final_touch_distance (m) over touch_iterations outer
  // iterations, then a closing f_E-step at it (solvers/touch_continuation.h).
  double final_touch_distance;
  int touch_iterations;
};

struct Scene {
  BodySettings body;
  EnvironmentSettings environment;
  Eigen::Vector3d gravity;  // m/s².
  HorizonSettings horizon;
  InitialPose initial;
  TaskSettings task;
  ControllerSettings controller;
  SolverSettings solver;
  PhysicsWeights weights;
  RegularizerWeights regularizers;
  ContactSettings contact;
  // Present in planar mode: the normal (non-zero, ⟂ gravity, normalized on use) of the
  // vertical plane the motion is restricted to.
  std::optional<Eigen::Vector3d> planar_normal;
};

// A value given for one scene key outside the file, e.g. by a command-line flag
// (--outer_iterations for solver.outer_iterations). It replaces the file's value before
// validation, so the schema checks it like any other; a rejection names `origin`.
struct SceneOverride {
  std::string key;     // Dotted key path of a schema value, e.g. "solver.outer_iterations".
  std::string value;   // JSON text: "50", "\"lbfgs\"", "[0, 0, 1]".
  std::string origin;  // For messages, e.g. "--outer_iterations".
};

// Loads a scene file. Fails on unreadable or malformed JSON, an unknown key, a wrong type, a
// value out of range, a missing mesh file or inconsistent settings; the message names the file,
// the key path (e.g. body.material.poisson_ratio) and the value. Nothing is half-loaded. The
// schema (core/scene/scene_schema.cc) holds the one default of every key: the structs above
// have none, and a Scene comes only from here.
StatusOr<Scene> LoadScene(const std::string& path, const std::vector<SceneOverride>& overrides = {});
// The same from JSON text; relative paths resolve against `base_dir`; `source` names the
// text in messages.
StatusOr<Scene> ParseScene(const std::string& json_text, const std::string& base_dir,
                           const std::string& source = "<string>",
                           const std::vector<SceneOverride>& overrides = {});

// The scene as a complete JSON document (every key explicit, paths absolute); parsing it gives
// back an equal scene.
std::string SceneToJson(const Scene& scene);
Status SaveScene(const Scene& scene, const std::string& path);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_SCENE_SCENE_H_
