// The one schema of deformplan scene files: every key with its type, default, range and a line
// of documentation. The loader validates and fills defaults from it, and the help text and the
// markdown reference are generated from it, so the three never disagree.
#ifndef DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_H_
#define DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_H_

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/base/status.h"

namespace deformplan {

enum class SchemaType {
  kObject,          // A group of keys; always present (filled with its defaults if absent).
  kOptionalObject,  // A group of keys that is absent unless the file has it (e.g. a task term).
  kObjectArray,     // A list of objects; the element keys are listed under "<path>[]".
  kBool,
  kInteger,
  kNumber,
  kString,    // One of the '|'-separated choices.
  kFile,      // A path, relative to the scene file's folder; must name an existing file.
  kVector3,   // Three numbers; the range applies to each component.
};

// A closed or open interval of allowed values; the default allows everything finite.
struct SchemaRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // true: lo itself is excluded.
  bool hi_open = false;

  bool Contains(double value) const;
  std::string ToString() const;  // "(-1, 0.5)", "[0, inf)", ...
};

struct SchemaEntry {
  const char* path;           // Dotted key path, e.g. "body.material.poisson_ratio".
  SchemaType type;
  const char* default_value;  // JSON text of the default; nullptr: required in its group.
  SchemaRange range;          // For kInteger, kNumber and kVector3 components.
  const char* choices;        // For kString: "voxel|tetgen"; else nullptr.
  const char* unit;           // "m", "Pa", "" ...
  const char* doc;            // One line.
};

// The table, in document order.
const std::vector<SchemaEntry>& SceneSchema();

// A plain-text reference of every key (what `deformplan_optimize --helpscene` prints).
std::string SceneSchemaHelp();
// The same reference as a markdown table, and written to a file for the docs.
std::string SceneSchemaMarkdown();
Status WriteSceneSchemaMarkdown(const std::string& path);

// Checks `document` against the schema and fills in every missing key that has a default, in
// place. kFile values are resolved against `base_dir` and replaced by the resolved path. On
// failure the message names the key path (array elements as "environment.obstacles[1].mesh")
// and the offending value, and `document` must be discarded.
Status ValidateAndFillScene(nlohmann::ordered_json* document, const std::string& base_dir);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_H_
