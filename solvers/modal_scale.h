// How big the body's deformation modes are at p_0: what a unit of u_k moves, how stiff it is,
// and at what frequency it rings. The random start (solvers/random_guess.h) and the initial
// controller excitation (solvers/controller_step.h) use it to state their sizes relative to
// the body, so that one scene key means the same on a 0.6 m swimmer and a 1 m spider.
#ifndef DEFORMPLAN_SOLVERS_MODAL_SCALE_H_
#define DEFORMPLAN_SOLVERS_MODAL_SCALE_H_

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

struct ModalScales {
  // r: the mass-weighted RMS vertex displacement per unit u_k, sqrt(M_k / M) with the modal
  // mass M_k = Σ_j m_j |∂v_j/∂u_k|² (m per unit of u_k).
  Eigen::VectorXd displacement;
  // r: K_kk = ∂²P/∂u_k² at p_0, the generalized force per unit of u_k (static response).
  Eigen::VectorXd stiffness;
  // r: sqrt(K_kk / M_k), rad/s (the modal frequency for mass-orthogonal modes).
  Eigen::VectorXd frequency;
};

// At configuration p (n). Derivatives are taken at p, so for the RS model the figures are
// those of small deformations about p's u.
ModalScales ComputeModalScales(const ReducedModel& model, const Eigen::VectorXd& p);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_MODAL_SCALE_H_
