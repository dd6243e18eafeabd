// The guard on every JSON document a tool writes: nlohmann writes NaN and Inf as `null`, so a
// non-finite figure would reach summary.json looking like a missing one.
#ifndef DEFORMPLAN_CORE_SCENE_FINITE_JSON_H_
#define DEFORMPLAN_CORE_SCENE_FINITE_JSON_H_

#include <string>

#include <nlohmann/json.hpp>

namespace deformplan {

// The dotted path ("cost.total", "frequencies_hz[3]") of the first NaN or Inf number in `json`
// (depth first, in document order); "" when every number is finite.
std::string FirstNonFiniteNumber(const nlohmann::ordered_json& json);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_SCENE_FINITE_JSON_H_
