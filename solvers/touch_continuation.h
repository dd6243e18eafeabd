// Continuation on the touch distance [deformplan] (issue 10: contact at contact). The f_E-step
// (docs/method.md §5.3) loads only contacts within the touch distance of the world. Loading
// from far (1 cm) lets a hovering or sinking start find its support; loading only from near
// keeps the plan's forces on touching vertices. So the hybrid loop starts wide and narrows:
// outer iteration k loads contacts within d_k = d_0 (d_f / d_0)^(min(k, K) / K), a geometric
// ramp from d_0 = contact.touch_distance down to d_f = final_distance over K = iterations, and
// the run ends with a closing f_E-step at d_f on the final trajectory, so that the forces it
// returns act only at vertices within d_f of the world in the configuration it returns.
#ifndef DEFORMPLAN_SOLVERS_TOUCH_CONTINUATION_H_
#define DEFORMPLAN_SOLVERS_TOUCH_CONTINUATION_H_

#include <string>

namespace deformplan {

struct TouchContinuation {
  // d_f, m, > 0 (contact.final_touch_distance). Below the 2 mm at which summary.json calls a
  // contact touching; at or above d_0 the distance stays d_0 (no ramp).
  double final_distance = 0.0015;
  // K ≥ 0 (contact.touch_iterations): outer iterations of the ramp (0: d_f from the start).
  int iterations = 20;

  bool IsValid(std::string* why) const;

  // d_k for outer iteration k ≥ 0 of a ramp starting at d_0 = start (> 0).
  double DistanceAt(double start, int k) const;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_TOUCH_CONTINUATION_H_
