// What one spacetime optimization solves: the body's reduced model, its environment, the
// horizon, the task and the weights (docs/method.md §2). Built from a Scene by the tools.
#ifndef DEFORMPLAN_SOLVERS_PLAN_PROBLEM_H_
#define DEFORMPLAN_SOLVERS_PLAN_PROBLEM_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/world/contact_set.h"
#include "core/control/dmp.h"
#include "core/world/environment.h"
#include "core/model/generalized_force.h"
#include "core/model/reduced_model.h"
#include "core/scene/scene.h"
#include "core/base/status.h"
#include "core/base/unset.h"
#include "residuals/eom_residual.h"

namespace deformplan {

// Fields that mirror a scene key have no default here (kUnset, 0 or empty): BuildScenePlan sets
// them from the scene, whose schema holds the one default; IsValid rejects a field left unset.
struct PlanProblem {
  const ReducedModel* model = nullptr;        // Not owned; must outlive the optimizer.
  const Environment* environment = nullptr;   // Static world; null for a fluid-only scene.
  std::vector<int> contact_candidates;        // Surface vertices that may touch the world.
  double friction = kUnset;                   // Coulomb μ > 0 (environment.friction).
  int num_frames = 0;                         // T ≥ 1: frames 0..T, p_0 given and fixed.
  double time_step = kUnset;                  // h, s.
  Eigen::VectorXd initial;                    // p_0 (n); the body starts at rest.
  Eigen::Vector3d gravity = Eigen::Vector3d::Constant(kUnset);  // m/s².
  double body_size = 1.0;                     // Bounding-box diagonal, m (torque scale).
  EomWeights eom;                             // λ_EOM, λ_DMP, kinetic vertex set.
  PhysicsWeights weights{};                   // env, shuffle, collision (eom/dmp from `eom`).
  ContactSetOptions contact_set;
  double collision_margin = kUnset;           // δ ≥ 0, m (contact.collision_margin).
  // > 0, m (contact.touch_distance): the f_E-step gives zero force to a contact whose vertex
  // is farther than this from the world, so forces act only at contact.
  double touch_distance = kUnset;
  // ≥ 0, m (∞: every candidate). A P-step penalizes obstacle collision only for candidates
  // within δ + slack of an obstacle at its start: a vertex farther away meets the hinge only
  // if LM moves it more than the slack within one P-step, and the next P-step re-decides.
  double collision_slack = 0.05;
  // The body's boundary triangles (3 × F, model vertex numbering, outward) for C_COLL,SELF;
  // empty: no self-collision term.
  Eigen::Matrix3Xi surface_triangles;
  RegularizerWeights regularizers{};          // λ_u, λ_du; 0 = off.
  TaskSettings task;
  DmpShape dmp;                               // num_outputs = r; t_end = T h if non-periodic.
  std::optional<Eigen::Vector3d> planar_normal;  // Restrict motion to this vertical plane.
  // Swimming: the fluid drag on p_{i+1} (not owned); contact forces are then not used.
  const GeneralizedForce* external_force = nullptr;

  int dof() const { return model->dof(); }
  double t_end() const { return num_frames * time_step; }
  // False, naming the field and value, when a field is inconsistent.
  bool IsValid(std::string* why) const;
};

// The weights C_ENV and C_SHUFFLE enter the objective with, unit-free like C_EOM (issue 10;
// docs/method.md §2): forces in units of F_ref = eom.force_scale, distances in units of the
// body size L, slip velocities in units of L / t_end, so that
//   C_ENV = λ_ENV Σ |f / F_ref|² (d / L)²,  C_SHUFFLE = λ_SHUFFLE Σ |f / F_ref|² |Π_t Δv / h|² (t_end / L)²
// mean the same for a 5 cm and a 5 m body. The returned factors multiply |f|² d² and
// |f|² |Π_t Δv|² / h².
double EnvCoefficient(const PlanProblem& plan);
double ShuffleCoefficient(const PlanProblem& plan);

// Frame configurations over the horizon: column i is p_i, i = 0..T (n × (T + 1)).
using Trajectory = Eigen::MatrixXd;

// External (contact) forces: forces[i] is 3 × |contact_candidates|, the force f_E,j,i on
// candidate j in frame i's equations (acting at v_j(p_{i+1})), zero off the contact set.
using ContactForces = std::vector<Eigen::Matrix3Xd>;

// The candidates' positions paired with each frame's forces, v_j(p_{i+1}) (T entries of
// 3 × |contact_candidates|), as ContactSet::Update takes them.
std::vector<Eigen::Matrix3Xd> CandidatePositions(const PlanProblem& plan, const Trajectory& frames);

// Planar mode: the coordinates of p that stay constant (out-of-plane translation and rotation
// about in-plane axes), ascending. Only axis-aligned plane normals are supported.
std::vector<int> OutOfPlaneCoordinates(const FrameLayout& layout, const Eigen::Vector3d& normal);

// OK when `frames` is n × (T + 1) for `plan`; otherwise the error gives both shapes.
Status CheckTrajectoryShape(const PlanProblem& plan, const Trajectory& frames);

// What every optimizer checks first: the plan, its options (anything with
// `bool IsValid(std::string*) const`) and the starting trajectory's shape.
template <typename Options>
Status CheckOptimizerInputs(const PlanProblem& plan, const Options& options,
                            const Trajectory& initial) {
  std::string why;
  if (!plan.IsValid(&why) || !options.IsValid(&why)) return Status::Error(why);
  return CheckTrajectoryShape(plan, initial);
}

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PLAN_PROBLEM_H_
