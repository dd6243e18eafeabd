// JSON from strangers: parsed with a bounded nesting depth (the parser recurses, so a document
// nested 100,000 deep would overflow the stack), numbers that must fit a double (1e400 is an
// error, not an exception), and duplicate keys in one object refused instead of silently
// keeping the last.
#ifndef DEFORMPLAN_CORE_SCENE_STRICT_JSON_H_
#define DEFORMPLAN_CORE_SCENE_STRICT_JSON_H_

#include <string>

#include <nlohmann/json.hpp>

#include "core/base/status.h"

namespace deformplan {

struct StrictJsonOptions {
  int max_depth = 64;  // Arrays and objects nested deeper than this are refused; ≥ 1.
};

// Parses `text`; errors start with `source` and say what is wrong and where (line/column from
// the parser, or the duplicated key's path).
StatusOr<nlohmann::ordered_json> ParseStrictJson(const std::string& text, const std::string& source,
                                                 const StrictJsonOptions& options = {});

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_SCENE_STRICT_JSON_H_
