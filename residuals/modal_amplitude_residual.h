// Regularizer on the deformation of one frame: keeps |u| moderate so that the optimizer
// cannot meet a task by deforming the body instead of moving it (e.g. a jump met by
// stretching upward with the base left on the ground).
#ifndef DEFORMPLAN_RESIDUALS_MODAL_AMPLITUDE_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_MODAL_AMPLITUDE_RESIDUAL_H_

#include <memory>

#include <ceres/cost_function.h>
#include <Eigen/Core>

#include "core/reduced_model.h"

namespace deformplan {

// S_u: the r × n selector of the u-block of a frame configuration p = [u; c; w].
Eigen::MatrixXd ModalSelector(const FrameLayout& layout);

// r = sqrt(λ_u) u_i (r residuals): λ_u |u_i|², u_i the deformation coordinates of frame i in
// the model's own reduced coordinates, λ_u ≥ 0. Blocks: [p_i].
std::unique_ptr<ceres::CostFunction> MakeModalAmplitudeResidual(const FrameLayout& layout,
                                                                double weight);

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_MODAL_AMPLITUDE_RESIDUAL_H_
