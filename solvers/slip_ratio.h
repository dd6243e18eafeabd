// How much a plan slides on its contacts, relative to how far it goes: a pure roll has slip
// ratio 0 (up to the discretization, see below), a pure slide 1.
#ifndef DEFORMPLAN_SOLVERS_SLIP_RATIO_H_
#define DEFORMPLAN_SOLVERS_SLIP_RATIO_H_

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "solvers/plan_objective.h"
#include "solvers/plan_problem.h"

namespace deformplan {

// One loaded contact over one step: its material point at p_i (`before`) and at p_{i+1}
// (`after`, where frame i's force acts), the world's unit normal there and |f|.
struct LoadedContactStep {
  Eigen::Vector3d before, after, normal;
  double force = 0;  // N, > 0.
};

struct SlipFigures {
  // Σ over frames with a loaded contact of the force-weighted mean, over that frame's loaded
  // contacts, of |Π_t (after − before)|, Π_t = I − n nᵀ: the tangential displacement C_SHUFFLE
  // penalizes (its slip velocity times h), m. Weighted by force, so that a lightly loaded
  // contact dragging along counts less than the one the body stands on.
  double slip_travel = 0;
  double com_path = 0;  // Σ_i |c_{i+1} − c_i|, the centre of mass's path length, m.
  // slip_travel / com_path; nullopt when the centre of mass does not move.
  std::optional<double> slip_ratio;
};

// `steps[i]`: frame i's loaded contacts (may be empty); `com`: c_0..c_T.
// A rigid disc of radius R rolling by θ per frame has slip_ratio 1 − sin θ / θ (the contact
// point's chord along the cycloid), e.g. 0.004 at 40 frames per turn.
SlipFigures ComputeSlip(const std::vector<std::vector<LoadedContactStep>>& steps,
                        const std::vector<Eigen::Vector3d>& com);

// The same for a plan: contacts with |f| > `loaded_force` of state.contacts[i], the normal
// that of the world's feature closest to v_j(p_{i+1}). Needs plan.environment.
SlipFigures ComputeSlip(const PlanProblem& plan, const Trajectory& frames, const PlanState& state,
                        double loaded_force);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_SLIP_RATIO_H_
