#include "core/study/study_manifest.h"

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/output_folder.h"
#include "core/scene/strict_json.h"

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;

std::string HexId(const std::string& text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, Fnv1a64(text.data(), text.size()));
  return hex;
}

std::string ManifestJson(const StudyManifest& m, const std::string& base_scene) {
  Json doc;
  doc["format"] = "deformplan_study 1";
  doc["study"] = m.study_file;
  doc["base_scene"] = base_scene;
  doc["rank_by"] = m.rank_by;
  doc["rank_goal"] = ToString(m.rank_goal);
  doc["keys"] = m.keys;
  Json runs = Json::array();
  for (const StudyRun& run : m.runs) {
    Json overrides = Json::object();
    for (const auto& [key, value] : run.overrides) overrides[key] = Json::parse(value);
    // The folders relative to the study's, for people and scripts; the loader checks them.
    runs.push_back({{"index", run.index},
                    {"id", run.id},
                    {"scene", "runs/" + run.id + "/scene.json"},
                    {"out", "runs/" + run.id + "/out"},
                    {"overrides", overrides}});
  }
  doc["runs"] = runs;
  return doc.dump(2) + "\n";
}

// The manifest's fields, each checked; `source` names the file in errors.
StatusOr<StudyManifest> ManifestFromJson(const Json& doc, const std::string& source) {
  const auto bad = [&](const std::string& field) {
    return Status::Error(source + ": " + field + " is missing or malformed");
  };
  if (!doc.is_object() || doc.value("format", "") != "deformplan_study 1")
    return bad("format (\"deformplan_study 1\")");
  StudyManifest m;
  if (!doc.contains("study") || !doc["study"].is_string()) return bad("study");
  m.study_file = doc["study"];
  if (!doc.contains("rank_by") || !doc["rank_by"].is_string()) return bad("rank_by");
  m.rank_by = doc["rank_by"];
  const Json goal = doc.value("rank_goal", Json());
  if (goal != "minimize" && goal != "maximize") return bad("rank_goal");
  m.rank_goal = goal == "minimize" ? RankGoal::kMinimize : RankGoal::kMaximize;
  if (!doc.contains("keys") || !doc["keys"].is_array()) return bad("keys");
  for (const Json& key : doc["keys"]) {
    if (!key.is_string()) return bad("keys");
    m.keys.push_back(key);
  }
  if (!doc.contains("runs") || !doc["runs"].is_array()) return bad("runs");
  for (const Json& r : doc["runs"]) {
    const std::string at = "runs[" + std::to_string(m.runs.size()) + "]";
    if (!r.is_object() || !r.contains("id") || !r["id"].is_string() ||
        r["id"].get<std::string>().size() != 16 || r.value("index", -1) != static_cast<int>(m.runs.size()) ||
        !r.contains("overrides") || !r["overrides"].is_object())
      return bad(at);
    StudyRun run{static_cast<int>(m.runs.size()), r["id"], {}};
    if (run.id.find_first_not_of("0123456789abcdef") != std::string::npos) return bad(at + ".id");
    if (r.value("scene", "") != "runs/" + run.id + "/scene.json") return bad(at + ".scene");
    if (r.value("out", "") != "runs/" + run.id + "/out") return bad(at + ".out");
    for (const auto& [key, value] : r["overrides"].items()) run.overrides.emplace_back(key, value.dump());
    m.runs.push_back(std::move(run));
  }
  return m;
}

}  // namespace

StatusOr<StudyManifest> PlanStudy(const StudySpec& spec, const std::string& dir) {
  StudyManifest m;
  m.dir = dir;
  m.study_file = std::filesystem::absolute(spec.source).lexically_normal().string();
  m.rank_by = spec.rank_by;
  m.rank_goal = spec.rank_goal;
  for (const StudyAxis& axis : spec.axes) m.keys.push_back(axis.key);
  std::vector<std::pair<std::string, std::string>> files;
  std::map<std::string, int> index_of_id;
  for (const std::vector<SceneOverride>& overrides : ExpandStudy(spec)) {
    StatusOr<Scene> scene = LoadScene(spec.base_scene, overrides);
    if (!scene.ok()) return scene.status();
    const std::string resolved = SceneToJson(scene.value());
    StudyRun run{static_cast<int>(m.runs.size()), HexId(resolved), {}};
    for (const SceneOverride& o : overrides) run.overrides.emplace_back(o.key, o.value);
    // Two variants that resolve to one scene (e.g. 1 and 1.0) would share a folder.
    if (const auto [it, fresh] = index_of_id.emplace(run.id, run.index); !fresh)
      return Status::Error(spec.source + ": runs " + std::to_string(it->second) + " and " +
                           std::to_string(run.index) + " resolve to the same scene");
    files.emplace_back(m.SceneFile(run), resolved);
    m.runs.push_back(std::move(run));
  }
  const std::string manifest = ManifestJson(m, spec.base_scene);
  const std::string manifest_path = dir + "/manifest.json";
  if (std::filesystem::exists(manifest_path)) {
    StatusOr<std::string> existing = ReadWholeFile(manifest_path);
    if (existing.ok() && existing.value() == manifest) return m;
    return Status::Error(manifest_path + " holds another study; plan into a new folder");
  }
  for (const StudyRun& run : m.runs)
    if (Status made = CreateOutputFolder(m.RunFolder(run)); !made.ok()) return made;
  files.emplace_back(manifest_path, manifest);  // Last: a manifest means every scene is there.
  if (Status written = WriteFilesAtomically(files); !written.ok()) return written;
  return m;
}

StatusOr<StudyManifest> LoadStudyManifest(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  StatusOr<std::string> text = ReadWholeFile(path, 64 << 20);
  if (!text.ok()) return Status::Error("study manifest " + text.status().message());
  StatusOr<Json> doc = ParseStrictJson(text.value(), path);
  if (!doc.ok()) return doc.status();
  StatusOr<StudyManifest> m = ManifestFromJson(doc.value(), path);
  if (!m.ok()) return m.status();
  m.value().dir = dir;
  return m;
}

}  // namespace deformplan
