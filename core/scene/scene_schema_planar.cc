// The optional restriction of the motion to a vertical plane.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> PlanarSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"planar", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Restrict the motion to a vertical plane (2D problems)."},
    {"planar.normal", T::kVector3, nullptr, Rate(), nullptr, "",
     "Normal of the plane of motion; perpendicular to gravity."},
  };
}

}  // namespace deformplan
