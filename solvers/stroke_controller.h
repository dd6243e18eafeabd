// A hand-made periodic stroke as a DMP controller (docs/method.md §4): the diagnostic that asks
// whether a body can swim at all in this model, before asking the optimizer to find a gait.
// Each driven mode k follows an asymmetric triangle wave in time, a fast power stroke and a slow
// recovery, optionally with a phase lag per mode (a travelling wave across the mode set), and
// q_k = K_kk u_k + M_k ü_k drives it: the modal equation of a mass-orthogonal mode at rest, so
// that a stroke faster than the mode's own frequency is still followed (drag and the coupling
// between modes are left to the simulation). It is never a scene's start: it drives
// deformplan_simulate through deformplan_stroke's controller.json.
#ifndef DEFORMPLAN_SOLVERS_STROKE_CONTROLLER_H_
#define DEFORMPLAN_SOLVERS_STROKE_CONTROLLER_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/control/dmp.h"
#include "solvers/modal_scale.h"

namespace deformplan {

struct StrokeOptions {
  double period = 2.0;          // τ, s; > 0.
  double power_fraction = 0.2;  // Share of the period spent on the power stroke; in (0, 1).
  // Stroke half-amplitude as the mass-weighted RMS vertex displacement of each driven mode, in
  // body sizes; ≥ 0.
  double amplitude = 0.05;
  double phase_step = 0;  // Phase lag of driven mode i behind mode i − 1, rad; finite.
  std::vector<int> modes;      // Driven modes (indices into u, each once); empty: all of them.
  std::vector<double> signs;  // Per entry of modes, ±1 (the opposite stroke); empty: all +1.
  double alpha = 6.0;         // α_n of every neuron (narrow bumps fit the corners); > 0.
  // Add the inertial force M_k ü_k (M_k = K_kk / ω_k², the modal mass) to the static K_kk u_k;
  // false holds the wave quasi-statically, which the body follows only well below ω_k.
  bool inertial = true;

  // False, with the field and value in *why, if a field is out of range for r modes.
  bool IsValid(int num_modes, std::string* why) const;
};

// The triangle wave of StrokeOptions at phase φ (rad): −1 → +1 linearly over the power
// fraction of the period, back to −1 over the rest. Periodic in φ with period 2π.
double StrokeProfile(double phase, double power_fraction);

// W of a periodic `dmp` (r outputs = the model's modes) for the stroke u_k(t) = s_k (amplitude
// L / d_k) StrokeProfile(2π t/τ − i phase_step) of the i-th driven mode k (0 for the others):
// u is first fitted by the DMP's own basis (μ_n = 2πn/N), which smooths the corners, and D(t)
// then fits q_k = K_kk u_k (+ M_k ü_k, ü by central differences of the smooth fit), both by
// least squares over the period. CHECKs options.IsValid.
Eigen::VectorXd StrokeControllerParameters(const Dmp& dmp, const ModalScales& scales,
                                           double body_size, const StrokeOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_STROKE_CONTROLLER_H_
