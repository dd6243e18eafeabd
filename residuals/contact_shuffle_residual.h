// C_SHUFFLE for one contact: a loaded contact must not slide.
#ifndef DEFORMPLAN_RESIDUALS_CONTACT_SHUFFLE_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_CONTACT_SHUFFLE_RESIDUAL_H_

#include <ceres/cost_function.h>
#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(λ_SHUFFLE) |f_j,i| Π_t (v_j(p_{i+1}) − v_j(p_i)) / h ∈ R³, with Π_t = I − n nᵀ the
// tangential projector at the contact (n held constant in the P-step, like the force).
// Parameter blocks: [p_{i+1}, p_i] (n each).
class ContactShuffleResidual final : public ceres::CostFunction {
 public:
  ContactShuffleResidual(const ReducedModel& model, int vertex, const Eigen::Vector3d& normal,
                         double force_magnitude, double time_step, double weight);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const ReducedModel& model_;
  int vertex_;
  Eigen::Matrix3d projector_;  // sqrt(λ) |f| / h · Π_t.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_CONTACT_SHUFFLE_RESIDUAL_H_
