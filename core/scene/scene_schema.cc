#include "core/scene/scene_schema.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/scene/scene_schema_sections.h"

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;
using T = SchemaType;

// Every key, in document order: the sections of scene_schema_sections.h joined.
const std::vector<SchemaEntry>& Table() {
  static const std::vector<SchemaEntry> table = [] {
    std::vector<SchemaEntry> all;
    for (const std::vector<SchemaEntry>& section : {
        BodySchema(),
        EnvironmentSchema(),
        MotionSchema(),
        TaskSchema(),
        ControllerSchema(),
        SolverSchema(),
        ObjectiveSchema(),
        ContactSchema(),
        PlanarSchema(),
        })
      all.insert(all.end(), section.begin(), section.end());
    return all;
  }();
  return table;
}

const char* TypeName(SchemaType type) {
  switch (type) {
    case T::kObject: return "object";
    case T::kOptionalObject: return "optional object";
    case T::kObjectArray: return "array of objects";
    case T::kBool: return "bool";
    case T::kInteger: return "integer";
    case T::kNumber: return "number";
    case T::kString: return "string";
    case T::kFile: return "file path";
    case T::kVector3: return "[x, y, z]";
  }
  LOG(FATAL) << "unhandled SchemaType " << static_cast<int>(type);
  return "";
}

// "range (-1, 0.5)", "one of voxel|tetgen" or "" for an entry.
std::string Constraint(const SchemaEntry& e) {
  if (e.type == T::kString) return std::string("one of ") + e.choices;
  if (e.type != T::kInteger && e.type != T::kNumber && e.type != T::kVector3) return "";
  if (std::isinf(e.range.lo) && std::isinf(e.range.hi)) return "";
  return e.range.ToString();
}

// The default column of the markdown reference.
std::string Default(const SchemaEntry& e) {
  if (e.default_value) return std::string("`") + e.default_value + "`";
  if (e.type == T::kObject) return "";
  if (e.type == T::kOptionalObject) return "optional";
  return "required";
}

// The entries directly under `prefix` ("" for the root, "environment.obstacles[]" for array
// elements), with their last path component.
std::vector<std::pair<std::string, const SchemaEntry*>> Children(const std::string& prefix) {
  std::vector<std::pair<std::string, const SchemaEntry*>> children;
  const std::string head = prefix.empty() ? "" : prefix + ".";
  for (const SchemaEntry& e : Table()) {
    const std::string path = e.path;
    if (path.size() <= head.size() || path.compare(0, head.size(), head) != 0) continue;
    const std::string rest = path.substr(head.size());
    if (rest.find('.') == std::string::npos) children.emplace_back(rest, &e);
  }
  return children;
}

Status BadValue(const std::string& where, const Json& value, const std::string& expected) {
  return Status::Error(where + " = " + value.dump() + ": expected " + expected);
}

Status CheckNumber(const SchemaEntry& e, const std::string& where, const Json& value) {
  const double x = value.get<double>();
  if (!std::isfinite(x) || !e.range.Contains(x)) {
    return BadValue(where, value, "a value in " + e.range.ToString());
  }
  return Status::Ok();
}

Status ValidateObject(Json* object, const std::string& schema_prefix,
                      const std::string& display_prefix, const std::string& base_dir);

// Validates one present value; may rewrite it (resolved file paths, filled groups).
Status ValidateValue(const SchemaEntry& e, const std::string& where, Json* value,
                     const std::string& base_dir) {
  switch (e.type) {
    case T::kObject:
    case T::kOptionalObject:
      if (!value->is_object()) return BadValue(where, *value, "an object");
      return ValidateObject(value, e.path, where, base_dir);
    case T::kObjectArray: {
      if (!value->is_array()) return BadValue(where, *value, "an array of objects");
      for (size_t i = 0; i < value->size(); ++i) {
        const std::string element = where + "[" + std::to_string(i) + "]";
        Json& item = (*value)[i];
        if (!item.is_object()) return BadValue(element, item, "an object");
        const Status status = ValidateObject(&item, std::string(e.path) + "[]", element, base_dir);
        if (!status.ok()) return status;
      }
      return Status::Ok();
    }
    case T::kBool:
      if (!value->is_boolean()) return BadValue(where, *value, "true or false");
      return Status::Ok();
    case T::kInteger: {
      if (!value->is_number_integer()) return BadValue(where, *value, "an integer");
      // Integers become `int`: a larger value would wrap around (frame 4294967297 acting as 1).
      const double x = value->get<double>();
      if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
        return BadValue(where, *value, "an integer in the 32-bit range");
      return CheckNumber(e, where, *value);
    }
    case T::kNumber:
      if (!value->is_number()) return BadValue(where, *value, "a number");
      return CheckNumber(e, where, *value);
    case T::kString: {
      if (!value->is_string()) return BadValue(where, *value, std::string("one of ") + e.choices);
      const std::string choices = std::string("|") + e.choices + "|";
      if (choices.find("|" + value->get<std::string>() + "|") == std::string::npos) {
        return BadValue(where, *value, std::string("one of ") + e.choices);
      }
      return Status::Ok();
    }
    case T::kFile: {
      if (!value->is_string()) return BadValue(where, *value, "a file path");
      std::filesystem::path path = value->get<std::string>();
      if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
      path = path.lexically_normal();
      std::error_code error;
      if (!std::filesystem::is_regular_file(path, error)) {
        return Status::Error(where + " = " + value->dump() + ": no such file '" + path.string() +
                             "'");
      }
      *value = path.string();
      return Status::Ok();
    }
    case T::kVector3: {
      if (!value->is_array() || value->size() != 3 ||
          !std::all_of(value->begin(), value->end(), [](const Json& c) { return c.is_number(); })) {
        return BadValue(where, *value, "an array of 3 numbers");
      }
      for (const Json& component : *value) {
        const double x = component.get<double>();
        if (!std::isfinite(x) || !e.range.Contains(x)) {
          return BadValue(where, *value, "components in " + e.range.ToString());
        }
      }
      return Status::Ok();
    }
  }
  LOG(FATAL) << "unhandled SchemaType " << static_cast<int>(e.type);
  return Status::Ok();
}

Status ValidateObject(Json* object, const std::string& schema_prefix,
                      const std::string& display_prefix, const std::string& base_dir) {
  const auto children = Children(schema_prefix);
  const std::string head = display_prefix.empty() ? "" : display_prefix + ".";
  for (const auto& item : object->items()) {
    const bool known = std::any_of(children.begin(), children.end(),
                                   [&](const auto& child) { return child.first == item.key(); });
    if (!known) {
      std::string allowed;
      for (const auto& child : children) allowed += (allowed.empty() ? "" : ", ") + child.first;
      return Status::Error("unknown key '" + head + item.key() + "' (allowed here: " + allowed +
                           ")");
    }
  }
  for (const auto& [name, entry] : children) {
    const std::string where = head + name;
    if (!object->contains(name)) {
      if (entry->type == T::kOptionalObject) continue;
      if (entry->type == T::kObject) {
        (*object)[name] = Json::object();
      } else if (entry->default_value == nullptr) {
        return Status::Error("missing required key '" + where + "'");
      } else {
        (*object)[name] = Json::parse(entry->default_value);
      }
    }
    const Status status = ValidateValue(*entry, where, &(*object)[name], base_dir);
    if (!status.ok()) return status;
  }
  return Status::Ok();
}

}  // namespace

bool SchemaRange::Contains(double value) const {
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  return above && below;
}

std::string SchemaRange::ToString() const {
  auto number = [](double x) {
    if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
    std::ostringstream out;
    out << x;
    return out.str();
  };
  return std::string(lo_open || std::isinf(lo) ? "(" : "[") + number(lo) + ", " + number(hi) +
         (hi_open || std::isinf(hi) ? ")" : "]");
}

const std::vector<SchemaEntry>& SceneSchema() { return Table(); }

std::string SceneSchemaHelp() {
  std::ostringstream out;
  out << "deformplan scene file (JSON). Unknown keys are errors; missing keys take their "
         "defaults;\nrelative paths are relative to the scene file's folder.\n\n";
  for (const SchemaEntry& e : Table()) {
    out << e.path << "  (" << TypeName(e.type);
    if (*e.unit) out << ", " << e.unit;
    out << ")";
    if (e.default_value) {
      out << "  default: " << e.default_value;
    } else if (e.type != T::kObject) {
      out << "  " << (e.type == T::kOptionalObject ? "optional" : "required");
    }
    const std::string constraint = Constraint(e);
    if (!constraint.empty()) out << "  " << constraint;
    out << "\n    " << e.doc << "\n";
  }
  return out.str();
}

std::string SceneSchemaMarkdown() {
  std::ostringstream out;
  out << "| key | type | unit | default | allowed | meaning |\n"
      << "|---|---|---|---|---|---|\n";
  for (const SchemaEntry& e : Table()) {
    std::string constraint = Constraint(e);
    // A '|' inside a cell would end it.
    for (size_t at = constraint.find('|'); at != std::string::npos; at = constraint.find('|', at + 2)) {
      constraint.replace(at, 1, "\\|");
    }
    out << "| `" << e.path << "` | " << TypeName(e.type) << " | " << e.unit << " | "
        << Default(e) << " | " << constraint << " | "
        << e.doc << " |\n";
  }
  return out.str();
}

Status WriteSceneSchemaMarkdown(const std::string& path) {
  std::ofstream file(path);
  file << "# Scene file reference\n\nGenerated from the schema in `core/scene/scene_schema.cc`.\n\n"
       << SceneSchemaMarkdown();
  file.close();
  if (!file) return Status::Error("cannot write the scene reference to '" + path + "'");
  return Status::Ok();
}

Status ValidateAndFillScene(Json* document, const std::string& base_dir) {
  if (!document->is_object()) return BadValue("(scene root)", *document, "an object");
  return ValidateObject(document, "", "", base_dir);
}

}  // namespace deformplan
