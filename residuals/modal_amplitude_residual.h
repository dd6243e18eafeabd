// Regularizer on the deformation of one frame: keeps |u| moderate so that the optimizer
// cannot meet a task by deforming the body instead of moving it (e.g. a jump met by
// stretching upward with the base left on the ground).
#ifndef DEFORMPLAN_RESIDUALS_MODAL_AMPLITUDE_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_MODAL_AMPLITUDE_RESIDUAL_H_

#include <memory>

#include <ceres/cost_function.h>
#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// S_u: the r × n selector of the u-block of a frame configuration p = [u; c; w].
Eigen::MatrixXd ModalSelector(const FrameLayout& layout);

// The unit-free deformation size |u| / s with s = sqrt(M) L (M the total mass, kg; L the body
// size, m): for mass-orthonormal modes |u|² = Σ_j m_j |Φ_j u|², so |u|²/s² is the mass-weighted
// mean squared displacement of the modes relative to L² (0.01: about 10% of the body size).
double ModalScale(double total_mass, double body_size);

// r = sqrt(λ_u) u_i / s (r residuals): λ_u |u_i|²/s², u_i the deformation coordinates of
// frame i, s = ModalScale(...) > 0, λ_u ≥ 0 (unit-free). Blocks: [p_i].
std::unique_ptr<ceres::CostFunction> MakeModalAmplitudeResidual(const FrameLayout& layout,
                                                                double scale, double weight);

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_MODAL_AMPLITUDE_RESIDUAL_H_
