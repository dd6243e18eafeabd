#include "core/study/duration.h"

#include <cmath>
#include <cstdlib>

namespace deformplan {

StatusOr<double> ParseDuration(const std::string& text, const std::string& what) {
  const auto bad = [&] {
    return Status::Error(what + ": '" + text + "' is not a duration > 0 (e.g. 90, 90s, 20m, 1.5h)");
  };
  if (text.empty()) return bad();
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return bad();
  const std::string unit(end);
  double scale = 0;
  if (unit.empty() || unit == "s") scale = 1;
  else if (unit == "m") scale = 60;
  else if (unit == "h") scale = 3600;
  else return bad();
  if (!std::isfinite(value) || !(value > 0)) return bad();
  return value * scale;
}

}  // namespace deformplan
