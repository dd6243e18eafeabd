// A swimming start: the body bends in a travelling wave and drifts as the fluid drag makes it.
//
// Why: quadratic drag has zero derivative at zero velocity, so the static trajectory is a
// stationary point of the swimming objective and the optimizer stops there (README,
// "Swimmer"). A start that already moves the fluid gives it a gradient to follow. The wave is
// prescribed on the deformation coordinates only; the rigid coordinates (c, w) then follow
// from the rigid rows of each frame's equations of motion with the drag, solved frame by frame
// (a forward simulation of the unactuated DOFs), so the start leans on no "hand of god" force
// and its net motion is the one the wave really produces.
#ifndef DEFORMPLAN_SOLVERS_WAVE_GUESS_H_
#define DEFORMPLAN_SOLVERS_WAVE_GUESS_H_

#include <string>

#include <Eigen/Core>

#include "core/base/status.h"
#include "solvers/plan_problem.h"

namespace deformplan {

struct WaveGuessOptions {
  double frequency = 2.0;   // f, Hz; > 0.
  // Lateral amplitude at the tail as a fraction of the body length L; > 0.
  double amplitude = 0.1;
  double wavelength = 1.0;  // λ as a multiple of L; > 0.
  double ramp_time = 1.0;   // t_r, s: the amplitude eases in over [0, t_r]; > 0.
  int max_newton_iterations = 30;  // Per frame; ≥ 1.
  // A frame's rigid solve succeeds when its rigid EOM rows are at most this × F_ref (the plan's
  // force scale, N; torques in N m); in (0, 1).
  double residual_tolerance = 1e-9;

  // False, naming the field and value in *why, if a field is out of range.
  bool IsValid(std::string* why) const;
};

// The body's swimming frame at p_0, from the principal axes of its vertex positions: `axis`
// the long axis, pointing to the head; `lateral` the bending direction.
struct SwimmingFrame {
  Eigen::Vector3d axis;     // Unit; head = the end the body swims toward.
  Eigen::Vector3d lateral;  // Unit, ⟂ axis.
  double length = 0;        // L, the extent along `axis`, m.
};

// axis: the principal axis of largest extent, signed toward `target` − c_0 (+ its principal
// direction if that is perpendicular). lateral: normal × axis in planar mode (bending stays in
// the plane), else the principal axis of smallest extent (a fish bends across its width).
SwimmingFrame ComputeSwimmingFrame(const PlanProblem& plan, const Eigen::Vector3d& target);

// n × (T + 1), column 0 = plan.initial. Deformation: the mass-weighted least-squares fit, on
// the model's deformation coordinates at p_0, of the lateral displacement field
//   d_k(t) = A L e(t) s_k sin(2π f t − 2π s_k / λ) · lateral,
// s_k ∈ [0, 1] vertex k's distance from the head along the axis over L, e(t) the smoothstep
// ramp from 0 at t = 0 to 1 at t_r: a wave growing toward the tail and travelling from head to
// tail, which pushes the body head first. Rigid coordinates: for i = 0 … T − 1, Gauss–Newton
// on the rigid rows of C_EOM's frame-i equations (no control, the plan's external force)
// over the rigid coordinates of p_{i+1} (the in-plane ones in planar mode), starting from the
// constant-velocity extrapolation. The swimming direction is toward task.com_target when the
// plan has one. Fails, with the reason, on invalid options, without an external (drag) force,
// or when a frame's solve does not reach the tolerance (naming the frame and residual).
StatusOr<Trajectory> WaveGuess(const PlanProblem& plan, const WaveGuessOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_WAVE_GUESS_H_
