// Continuation on the touch distance [deformplan] (issue 10: contact at contact). The f_E-step
// (docs/method.md §5.3) loads only contacts within the touch distance of the world. Loading
// from far (1 cm) lets a hovering or sinking start find its support; loading only from near
// keeps the plan's forces on touching vertices. So the hybrid loop can start wide and narrow:
// outer iteration k loads contacts within d_k = d_0 (d_f / d_0)^(min(k, K) / K), a geometric
// ramp from d_0 = contact.touch_distance down to d_f = final_distance over K = iterations, and
// the run ends with a closing f_E-step at d_f on the final trajectory, so that the forces it
// returns act only at vertices within d_f of the world in the configuration it returns.
// Off by default (d_f = d_0's default, 1 cm): on the round ball of scenes/ball_roll.json and
// navigate.json the narrowing below about 2 mm lost the ground's support (README, "Physical
// checks"); the letter T scenes turn it on.
#ifndef DEFORMPLAN_SOLVERS_TOUCH_CONTINUATION_H_
#define DEFORMPLAN_SOLVERS_TOUCH_CONTINUATION_H_

#include <string>

namespace deformplan {

struct TouchContinuation {
  // d_f, m, > 0 (contact.final_touch_distance); at or above d_0 the distance stays d_0 and
  // there is neither a ramp nor a closing step. Below the 2 mm at which summary.json calls a
  // contact touching to narrow (the letter T scenes: 1.5 mm).
  double final_distance = 0.01;
  // K ≥ 0 (contact.touch_iterations): outer iterations of the ramp (0: d_f from the start).
  int iterations = 20;

  bool IsValid(std::string* why) const;

  // Whether a ramp starting at d_0 = start narrows at all (final_distance < start).
  bool Narrows(double start) const { return final_distance < start; }

  // d_k for outer iteration k ≥ 0 of a ramp starting at d_0 = start (> 0).
  double DistanceAt(double start, int k) const;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_TOUCH_CONTINUATION_H_
