// Settings of the interior-point contact-force solvers (QCQP and pyramid QP).
#ifndef DEFORMPLAN_SOLVERS_QCQP_SETTINGS_H_
#define DEFORMPLAN_SOLVERS_QCQP_SETTINGS_H_

#include <string>

namespace deformplan {

// Tolerances are relative: a residual passes when it is below tolerance × max(1, size of the
// terms it is made of), so the same settings serve forces of 1 N and of 1000 N.
struct QcqpSettings {
  int max_iterations = 100;               // Newton steps before kMaxIterations; > 0.
  double feasibility_tolerance = 1e-9;    // Relative primal and dual (stationarity) residual.
  double gap_tolerance = 1e-9;            // Relative primal-dual objective gap.
  double infeasibility_tolerance = 1e-9;  // Relative residual of an infeasibility certificate.
  double step_fraction = 0.99;            // Fraction of the step to the cone boundary; (0, 1).
  double min_step_length = 1e-10;         // A shorter step is kNumericalError; (0, 1).
  // Added to the diagonal of the reduced KKT matrix only (not to the objective), so a Hessian
  // that is only positive semidefinite still factorizes; relative to the largest diagonal entry.
  double static_regularization = 1e-11;  // >= 0 and < 1e-3 (larger would bias the steps).
  // A warm start moves the previous primal and dual slacks this far (relative to their size)
  // into the cones' interior: the interior-point method cannot start on the boundary.
  double warm_start_shift = 1e-2;  // (0, 1].

  // True when every field is in range; otherwise false with `why` naming the field and value.
  bool IsValid(std::string* why) const;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_QCQP_SETTINGS_H_
