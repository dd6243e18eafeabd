// Regularizer on the rate of deformation between consecutive frames. C_DMP already makes the
// control smooth in time, but Q is eliminated from the P-step, so nothing there stops u from
// jittering from frame to frame where the physics residual is flat (e.g. modes the contacts
// and gravity barely excite); this term damps that jitter.
#ifndef DEFORMPLAN_RESIDUALS_MODAL_VELOCITY_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_MODAL_VELOCITY_RESIDUAL_H_

#include <memory>

#include <ceres/cost_function.h>

#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(λ_du) (u_i − u_{i−1}) / (h s) (r residuals): λ_du |u̇_i|²/s² with the
// backward-difference deformation velocity, h the time step (s), s = ModalScale(...) (see
// modal_amplitude_residual.h), λ_du ≥ 0 in s², so that the cost is unit-free.
// Blocks: [p_i, p_{i−1}].
std::unique_ptr<ceres::CostFunction> MakeModalVelocityResidual(const FrameLayout& layout,
                                                               double time_step, double scale,
                                                               double weight);

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_MODAL_VELOCITY_RESIDUAL_H_
