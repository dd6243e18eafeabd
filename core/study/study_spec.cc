#include "core/study/study_spec.h"

#include <filesystem>
#include <regex>
#include <utility>

#include "core/base/binary_io.h"
#include "core/scene/strict_json.h"

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;

// "a..b" with integers a ≤ b: the values a, a+1, …, b.
StatusOr<std::vector<std::string>> RangeValues(const std::string& text, const std::string& where) {
  static const std::regex kRange(R"(\s*(-?\d{1,9})\s*\.\.\s*(-?\d{1,9})\s*)");
  std::smatch match;
  if (!std::regex_match(text, match, kRange))
    return Status::Error(where + ": '" + text + "' is neither a list nor a range \"first..last\" of integers");
  const long first = std::stol(match[1]), last = std::stol(match[2]);
  if (first > last) return Status::Error(where + ": range '" + text + "' is empty (first > last)");
  if (last - first >= kMaxStudyRuns)
    return Status::Error(where + ": range '" + text + "' has more than " +
                         std::to_string(kMaxStudyRuns) + " values");
  std::vector<std::string> values;
  for (long v = first; v <= last; ++v) values.push_back(std::to_string(v));
  return values;
}

StatusOr<StudyAxis> ParseAxis(const std::string& key, const Json& value, const std::string& where) {
  StudyAxis axis{key, {}};
  if (value.is_string()) {
    StatusOr<std::vector<std::string>> range = RangeValues(value.get<std::string>(), where);
    if (!range.ok()) return range.status();
    axis.values = std::move(range).value();
  } else if (value.is_array()) {
    if (value.empty()) return Status::Error(where + ": the list of values is empty");
    for (const Json& v : value) axis.values.push_back(v.dump());
  } else {
    return Status::Error(where + ": " + value.dump() +
                         " is neither a list of values nor a range \"first..last\"");
  }
  return axis;
}

StatusOr<std::string> StringKey(const Json& doc, const char* key, const std::string& source) {
  if (!doc.contains(key)) return Status::Error(source + ": " + key + " is missing");
  if (!doc[key].is_string() || doc[key].get<std::string>().empty())
    return Status::Error(source + ": " + key + ": " + doc[key].dump() + " is not a non-empty string");
  return doc[key].get<std::string>();
}

}  // namespace

const char* ToString(RankGoal goal) {
  switch (goal) {
    case RankGoal::kMinimize: return "minimize";
    case RankGoal::kMaximize: return "maximize";
  }
  LOG(FATAL) << "unhandled RankGoal " << static_cast<int>(goal);
  return "";
}

StatusOr<StudySpec> ParseStudySpec(const std::string& json_text, const std::string& base_dir,
                                   const std::string& source) {
  StatusOr<Json> parsed = ParseStrictJson(json_text, source);
  if (!parsed.ok()) return parsed.status();
  const Json& doc = parsed.value();
  if (!doc.is_object()) return Status::Error(source + ": a study is a JSON object");
  for (const auto& [key, value] : doc.items()) {
    if (key != "base_scene" && key != "overrides" && key != "rank_by" && key != "rank_goal")
      return Status::Error(source + ": unknown key '" + key +
                           "' (a study has base_scene, overrides, rank_by, rank_goal)");
  }
  StudySpec spec;
  spec.source = source;
  StatusOr<std::string> scene = StringKey(doc, "base_scene", source);
  if (!scene.ok()) return scene.status();
  spec.base_scene = (std::filesystem::path(base_dir) / scene.value()).lexically_normal().string();
  StatusOr<std::string> rank_by = StringKey(doc, "rank_by", source);
  if (!rank_by.ok()) return rank_by.status();
  spec.rank_by = rank_by.value();
  spec.rank_goal = RankGoal::kMinimize;
  if (doc.contains("rank_goal")) {
    const Json& goal = doc["rank_goal"];
    if (goal == "maximize") spec.rank_goal = RankGoal::kMaximize;
    else if (goal != "minimize")
      return Status::Error(source + ": rank_goal: " + goal.dump() + " is not \"minimize\" or \"maximize\"");
  }
  if (!doc.contains("overrides") || !doc["overrides"].is_object() || doc["overrides"].empty())
    return Status::Error(source + ": overrides must be a non-empty object of key path → values");
  size_t runs = 1;
  for (const auto& [key, value] : doc["overrides"].items()) {
    StatusOr<StudyAxis> axis = ParseAxis(key, value, source + ": overrides." + key);
    if (!axis.ok()) return axis.status();
    runs *= axis.value().values.size();
    if (runs > static_cast<size_t>(kMaxStudyRuns))
      return Status::Error(source + ": overrides: more than " + std::to_string(kMaxStudyRuns) +
                           " runs in the product");
    spec.axes.push_back(std::move(axis).value());
  }
  return spec;
}

StatusOr<StudySpec> LoadStudySpec(const std::string& path) {
  constexpr std::uintmax_t kMaxStudyBytes = 1 << 20;
  StatusOr<std::string> text = ReadWholeFile(path, kMaxStudyBytes);
  if (!text.ok()) return Status::Error("study file " + text.status().message());
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  return ParseStudySpec(text.value(), folder, path);
}

std::vector<std::vector<SceneOverride>> ExpandStudy(const StudySpec& spec) {
  std::vector<std::vector<SceneOverride>> runs = {{}};
  for (const StudyAxis& axis : spec.axes) {
    std::vector<std::vector<SceneOverride>> next;
    for (const std::vector<SceneOverride>& prefix : runs) {
      for (size_t k = 0; k < axis.values.size(); ++k) {
        std::vector<SceneOverride> run = prefix;
        run.push_back({axis.key, axis.values[k],
                       spec.source + ": overrides." + axis.key + "[" + std::to_string(k) + "]"});
        next.push_back(std::move(run));
      }
    }
    runs = std::move(next);
  }
  return runs;
}

}  // namespace deformplan
