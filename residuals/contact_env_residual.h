// C_ENV for one contact: a contact force may act only where the body touches.
#ifndef DEFORMPLAN_RESIDUALS_CONTACT_ENV_RESIDUAL_H_
#define DEFORMPLAN_RESIDUALS_CONTACT_ENV_RESIDUAL_H_

#include <ceres/sized_cost_function.h>
#include <Eigen/Core>

#include "core/world/environment.h"
#include "core/model/reduced_model.h"

namespace deformplan {

// r = sqrt(λ_ENV) |f_j,i| d(v_j(p_{i+1})), with f_j,i the (constant in the P-step) force on
// vertex j and d the signed distance to the static environment (docs/method.md §2). ∂d/∂v is
// environment's unit normal at the closest point. One parameter block: p_{i+1} (n).
class ContactEnvResidual final : public ceres::CostFunction {
 public:
  ContactEnvResidual(const ReducedModel& model, const Environment& environment, int vertex,
                     double force_magnitude, double weight);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const ReducedModel& model_;
  const Environment& environment_;
  int vertex_;
  double scale_;  // sqrt(λ_ENV) |f|.
};

}  // namespace deformplan

#endif  // DEFORMPLAN_RESIDUALS_CONTACT_ENV_RESIDUAL_H_
