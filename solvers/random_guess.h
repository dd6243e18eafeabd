// The seed's random start (chapter §4.4, Fig. 4.8 b): "a different random pose at every
// timestep". Each frame i ≥ 1 gets its own random modal coordinates and, optionally, a small
// random rigid offset from p_0; frame 0 is p_0. The body does not travel in it, so whatever
// travel a plan shows from this start the optimizer found (README, "Scenes").
#ifndef DEFORMPLAN_SOLVERS_RANDOM_GUESS_H_
#define DEFORMPLAN_SOLVERS_RANDOM_GUESS_H_

#include <cstdint>
#include <string>

#include "solvers/plan_problem.h"

namespace deformplan {

struct RandomGuessOptions {
  // Expected mass-weighted RMS vertex displacement of a frame's deformation, as a fraction of
  // the body size L (plan.body_size); ≥ 0. u_k ~ U(−s_k, s_k) with s_k = √3 · amplitude · L /
  // (√r · d_k), d_k the RMS displacement per unit u_k (solvers/modal_scale.h), so that every
  // mode carries the same share.
  double amplitude = 0.05;
  double translation = 0.0;  // c_i − c_0 ~ U(−t, t)³, m; ≥ 0.
  double rotation = 0.0;     // w_i − w_0 ~ U(−ρ, ρ)³, rad; ≥ 0.
  std::uint32_t seed = 0;    // Seed of the std::mt19937 that draws every frame in order.

  bool IsValid(std::string* why) const;
};

// n × (T + 1), frame 0 = plan.initial; in planar mode the out-of-plane coordinates keep p_0's
// values. The same options give the same trajectory, bit for bit. CHECKs options.IsValid.
Trajectory RandomGuess(const PlanProblem& plan, const RandomGuessOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_RANDOM_GUESS_H_
