#include "solvers/minimizer_options.h"

#include <cmath>
#include <sstream>

namespace deformplan {
namespace {

bool IsNonNegative(double value) { return value >= 0.0 && std::isfinite(value); }

}  // namespace

bool MinimizerOptions::SharedFieldsValid(const std::string& owner, std::string* why) const {
  std::ostringstream s;
  if (max_iterations < 1) {
    s << owner << ".max_iterations = " << max_iterations << " must be >= 1";
  } else if (!IsNonNegative(function_tolerance)) {
    s << owner << ".function_tolerance = " << function_tolerance << " must be finite, >= 0";
  } else if (!IsNonNegative(gradient_tolerance)) {
    s << owner << ".gradient_tolerance = " << gradient_tolerance << " must be finite, >= 0";
  } else if (!IsNonNegative(parameter_tolerance)) {
    s << owner << ".parameter_tolerance = " << parameter_tolerance << " must be finite, >= 0";
  } else {
    return true;
  }
  if (why != nullptr) *why = s.str();
  return false;
}

}  // namespace deformplan
