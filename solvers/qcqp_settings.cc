#include "solvers/qcqp_settings.h"

#include <cmath>
#include <sstream>

namespace deformplan {
namespace {

// Writes "QcqpSettings.<field> = <value> <requirement>" into `why` and returns false.
bool Reject(const char* field, double value, const char* requirement, std::string* why) {
  if (why != nullptr) {
    std::ostringstream message;
    message << "QcqpSettings." << field << " = " << value << " " << requirement;
    *why = message.str();
  }
  return false;
}

bool InOpenUnitInterval(double value) { return std::isfinite(value) && value > 0 && value < 1; }

}  // namespace

bool QcqpSettings::IsValid(std::string* why) const {
  if (max_iterations <= 0) return Reject("max_iterations", max_iterations, "must be > 0", why);
  if (!(std::isfinite(feasibility_tolerance) && feasibility_tolerance > 0))
    return Reject("feasibility_tolerance", feasibility_tolerance, "must be finite and > 0", why);
  if (!(std::isfinite(gap_tolerance) && gap_tolerance > 0))
    return Reject("gap_tolerance", gap_tolerance, "must be finite and > 0", why);
  if (!(std::isfinite(infeasibility_tolerance) && infeasibility_tolerance > 0))
    return Reject("infeasibility_tolerance", infeasibility_tolerance, "must be finite and > 0",
                  why);
  if (!InOpenUnitInterval(step_fraction))
    return Reject("step_fraction", step_fraction, "must be in (0, 1)", why);
  if (!InOpenUnitInterval(min_step_length))
    return Reject("min_step_length", min_step_length, "must be in (0, 1)", why);
  if (!(static_regularization >= 0 && static_regularization < 1e-3))
    return Reject("static_regularization", static_regularization, "must be in [0, 1e-3)", why);
  if (!(std::isfinite(warm_start_shift) && warm_start_shift > 0 && warm_start_shift <= 1))
    return Reject("warm_start_shift", warm_start_shift, "must be in (0, 1]", why);
  return true;
}

}  // namespace deformplan
