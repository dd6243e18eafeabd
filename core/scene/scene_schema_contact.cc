// Contact detection, candidates and the touch distance.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> ContactSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"contact", T::kObject, nullptr, Any(), nullptr, "", "Contact detection."},
    {"contact.distance_threshold", T::kNumber, "0.01", Distance(), nullptr, "m",
     "epsilon1: a vertex this close to the environment becomes a contact."},
    {"contact.force_ratio", T::kNumber, "0.01", Closed(0, 1), nullptr, "",
     "epsilon2: a far contact leaves when |f| < epsilon2 * max |f|."},
    {"contact.collision_margin", T::kNumber, "0.01", Closed(0, 1e3), nullptr, "m",
     "delta: collision penalties start at this distance."},
    {"contact.candidate_spacing", T::kNumber, "0", Closed(0, 1e3), nullptr, "m",
     "Contact candidates: at most one boundary vertex per cube of this side (the one nearest "
     "the cube's centre), so the contact and collision terms cost the same however finely "
     "the body is meshed; 0 makes every boundary vertex a candidate."},
    {"contact.touch_distance", T::kNumber, "0.01", OpenClosed(0, 1e3), nullptr, "m",
     "The f_E-step gives zero force to a contact farther than this from the environment "
     "(measured where its force acts). At 0.002 it left the tiny hovering-start test "
     "unsupported (rigid residual ratio 0.87), so it is where the touch distance starts; "
     "contact.final_touch_distance below it narrows it over the run."},
    {"contact.final_touch_distance", T::kNumber, "0.01", OpenClosed(0, 1e3), nullptr, "m",
     "Below contact.touch_distance, the touch distance narrows geometrically to this over "
     "contact.touch_iterations outer iterations, and a closing f_E-step at it solves the "
     "forces of the final trajectory, so loaded contacts end within it of the environment. "
     "At or above contact.touch_distance (the default): no narrowing. The letter T scenes "
     "use 0.0015; on the round ball it lost the ground's support."},
    {"contact.touch_iterations", T::kInteger, "20", Closed(0, 1000000), nullptr, "",
     "Outer iterations of the touch distance's narrowing (0: the final distance at once)."},
  };
}

}  // namespace deformplan
