#include "core/scene/strict_json.h"

#include <set>
#include <vector>

#include <glog/logging.h>

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;

// The deepest nesting of arrays and objects in `text`, outside strings; scanning stops once
// it exceeds `limit` (the text is refused then, whatever follows).
int NestingDepth(const std::string& text, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) break;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

}  // namespace

StatusOr<nlohmann::ordered_json> ParseStrictJson(const std::string& text, const std::string& source,
                                                 const StrictJsonOptions& options) {
  CHECK_GE(options.max_depth, 1);
  if (NestingDepth(text, options.max_depth) > options.max_depth) {
    return Status::Error(source + ": arrays or objects nested deeper than " +
                         std::to_string(options.max_depth) + " levels");
  }
  // The parser reports each key before its value; one set of seen keys per open object.
  std::vector<std::set<std::string>> keys;
  std::vector<std::string> path;
  std::string duplicate;
  const Json::parser_callback_t check_keys = [&](int, Json::parse_event_t event,
                                                 Json& parsed) {
    using Event = Json::parse_event_t;
    if (event == Event::object_start) {
      keys.emplace_back();
      path.emplace_back();
    } else if (event == Event::object_end) {
      keys.pop_back();
      path.pop_back();
    } else if (event == Event::key) {
      const std::string key = parsed.get<std::string>();
      path.back() = key;
      if (!keys.back().insert(key).second && duplicate.empty()) {
        for (const std::string& part : path) duplicate += (duplicate.empty() ? "" : ".") + part;
      }
    }
    return true;
  };
  Json doc;
  try {
    doc = Json::parse(text, check_keys);
  } catch (const Json::exception& e) {
    return Status::Error(source + ": malformed JSON: " + e.what());
  }
  if (!duplicate.empty())
    return Status::Error(source + ": key '" + duplicate + "' appears twice in one object");
  return doc;
}

}  // namespace deformplan
