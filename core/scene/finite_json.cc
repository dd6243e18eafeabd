#include "core/scene/finite_json.h"

#include <cmath>

namespace deformplan {
namespace {

std::string Search(const nlohmann::ordered_json& json, const std::string& path) {
  if (json.is_number_float()) return std::isfinite(json.get<double>()) ? "" : path;
  if (json.is_object()) {
    for (const auto& [key, value] : json.items()) {
      const std::string found = Search(value, path.empty() ? key : path + "." + key);
      if (!found.empty()) return found;
    }
  } else if (json.is_array()) {
    for (size_t k = 0; k < json.size(); ++k) {
      const std::string found = Search(json[k], path + "[" + std::to_string(k) + "]");
      if (!found.empty()) return found;
    }
  }
  return "";
}

}  // namespace

std::string FirstNonFiniteNumber(const nlohmann::ordered_json& json) {
  const std::string path = Search(json, "");
  // A non-finite document root (a bare number) still needs a name.
  return path.empty() && json.is_number_float() && !std::isfinite(json.get<double>()) ? "(root)"
                                                                                      : path;
}

}  // namespace deformplan
