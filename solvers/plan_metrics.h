// Physical quality figures of a finished plan, for summaries and tests.
#ifndef DEFORMPLAN_SOLVERS_PLAN_METRICS_H_
#define DEFORMPLAN_SOLVERS_PLAN_METRICS_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "solvers/plan_objective.h"
#include "solvers/slip_ratio.h"

namespace deformplan {

struct TaskError {
  double value = 0;  // Distance from the term's target.
  std::string unit;  // "m", "m/s", "rad" or "rad/s".
};

struct PlanMetrics {
  // The "hand of god" a plan leans on: RMS over frames of the unactuated rigid block of the
  // equations of motion (with the plan's contact forces, without control), the force part
  // divided by the reference force F = M max(|g|, L/t_end²) and the torque part by F L, with
  // L the body size: sqrt(|g_c/F|² + |g_w/(F L)|²) per frame. (Without gravity, as in a
  // fluid, L/t_end² — the acceleration that moves the body its size over the horizon —
  // replaces |g|.) The torque part is the generalized force on the rotation vector w.
  double rigid_residual_ratio = 0;
  // Largest friction-cone violation over frames and contacts, max(−f_n, |f_t| − μ f_n), N.
  double max_cone_violation = 0;
  // Contact at contact (issue 10), with an environment and forces. A contact is loaded when
  // |f| > kLoadedForceShare × the body's weight M |g| (M L/t_end² without gravity). The force
  // of frame i's equations acts at v_j(p_{i+1}), so distances are measured there.
  // max_loaded_contact_distance: over all frames, the largest signed distance to the world of
  // a loaded contact, m (0 without one). hover_frames: frames with a loaded contact while no
  // contact candidate of p_{i+1} is within kTouchingDistance of the world.
  double max_loaded_contact_distance = 0;
  int hover_frames = 0;
  // Per frame i = 0..T−1, the largest distance of its loaded contacts (where the figure above
  // comes from: take-off or landing frames), NaN in frames without one; empty without an
  // environment or forces.
  std::vector<double> loaded_contact_distance_by_frame;
  std::map<std::string, TaskError> task_errors;  // One per task term present.
  // Largest rise of the centre of mass above its start along "up" (−gravity, or +z), m.
  double com_rise = 0;
  // With an environment: per frame i = 0..T, WorldClearance of p_i (T + 1 entries), and the
  // longest run of consecutive frames whose clearance exceeds the contact distance ε1 (the
  // body airborne); empty and 0 without one.
  std::vector<double> clearance;
  int longest_flight = 0;
  // Rolling and navigation (issue 12): the angle the rigid frame sweeps (solvers/
  // rotation_swept.h), rad; the loaded contacts' slip (solvers/slip_ratio.h, with an
  // environment and forces); the closest approach to an obstacle mesh (solvers/
  // obstacle_clearance.h, with obstacles), m.
  double rotation_swept = 0;
  SlipFigures slip;
  std::optional<double> min_obstacle_clearance;
};

// The thresholds of the contact figures above: 1% of the weight, 2 mm.
inline constexpr double kLoadedForceShare = 0.01;
inline constexpr double kTouchingDistance = 0.002;

// The force above which a contact counts as loaded, N: kLoadedForceShare × M max(|g|, L/t_end²).
double LoadedForceThreshold(const PlanProblem& plan);

// The smallest signed distance from a contact candidate of configuration p to the world, m
// (negative: penetrating). Needs plan.environment.
double WorldClearance(const PlanProblem& plan, const Eigen::VectorXd& p);

// The figures of PlanMetrics that depend on the frames alone (any number of them, e.g. a
// replay longer than the plan): com_rise, clearance and longest_flight as defined there.
struct FlightMetrics {
  double com_rise = 0;
  std::vector<double> clearance;
  int longest_flight = 0;
};
FlightMetrics ComputeFlightMetrics(const PlanProblem& plan, const Trajectory& frames);
// The error of every task term present, keyed by term name (as PlanMetrics::task_errors).
std::map<std::string, TaskError> TaskErrors(const PlanProblem& plan, const Trajectory& frames);

// |c_T − c_0|, m: how far the centre of mass ends from where it started.
double Travel(const PlanProblem& plan, const Trajectory& frames);

PlanMetrics ComputePlanMetrics(const PlanProblem& plan, const Trajectory& frames,
                               const PlanState& state);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_PLAN_METRICS_H_
