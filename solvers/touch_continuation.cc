#include "solvers/touch_continuation.h"

#include <algorithm>
#include <cmath>

namespace deformplan {

bool TouchContinuation::IsValid(std::string* why) const {
  auto fail = [&](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (!(final_distance > 0 && std::isfinite(final_distance)))
    return fail("TouchContinuation.final_distance = " + std::to_string(final_distance) +
                " must be positive and finite");
  if (iterations < 0)
    return fail("TouchContinuation.iterations = " + std::to_string(iterations) +
                " must be non-negative");
  return true;
}

double TouchContinuation::DistanceAt(double start, int k) const {
  const double end = std::min(final_distance, start);
  if (k >= iterations) return end;
  return start * std::pow(end / start, static_cast<double>(k) / iterations);
}

}  // namespace deformplan
