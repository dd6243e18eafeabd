// Regularizer on the rate of deformation between consecutive frames. C_DMP already makes the
// control smooth in time, but Q is eliminated from the P-step, so nothing there stops u from
// jittering from frame to frame where the physics residual is flat (e.g. modes the contacts
// and gravity barely excite); this term damps that jitter.
#ifndef DEFORMPLAN_RESIDUALS_MODAL_VELOCITY_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_MODAL_VELOCITY_RESIDUAL_H_

#include <memory>

#include <ceres/cost_function.h>

#include "core/reduced_model.h"

namespace deformplan {

// r = sqrt(λ_du) (u_i − u_{i−1}) / h (r residuals): λ_du |u̇_i|² with the backward-difference
// deformation velocity, h the time step (s), λ_du ≥ 0 (s², so that the cost has the units of
// λ_u |u|²). Blocks: [p_i, p_{i−1}].
std::unique_ptr<ceres::CostFunction> MakeModalVelocityResidual(const FrameLayout& layout,
                                                               double time_step, double weight);

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_MODAL_VELOCITY_RESIDUAL_H_
