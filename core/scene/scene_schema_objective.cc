// The weights of the physics terms and the trajectory regularizers.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> ObjectiveSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"weights", T::kObject, nullptr, Any(), nullptr, "", "Weights of the physics terms."},
    {"weights.eom", T::kNumber, "1", OpenClosed(0, 1e8), nullptr, "", "lambda_EOM, physics violation."},
    {"weights.dmp", T::kNumber, "1", OpenClosed(0, 1e8), nullptr, "", "lambda_DMP, controller fit."},
    {"weights.env", T::kNumber, "1", Weight(), nullptr, "",
     "C_ENV, contact integrity: env * sum |f/F|^2 (d/L)^2, d the contact's distance to the "
     "world, F the reference force of weights.eom (M max(|g|, L/t_end^2)), L the body size "
     "(bounding-box diagonal), so the weight means the same at any body size."},
    {"weights.shuffle", T::kNumber, "1", Weight(), nullptr, "",
     "C_SHUFFLE, contact sliding: shuffle * sum |f/F|^2 |slip velocity / (L/t_end)|^2, the "
     "slip velocity the tangential motion of a loaded contact per time step / h."},
    {"weights.collision", T::kNumber, "1", Weight(), nullptr, "",
     "Penetration of static obstacles."},
    {"weights.self_collision", T::kNumber, "1", Weight(), nullptr, "",
     "C_COLL,SELF, self-penetration."},
    {"regularizers", T::kObject, nullptr, Any(), nullptr, "",
     "Small regularizers on the trajectory; 0 turns a term off."},
    {"regularizers.modal_amplitude", T::kNumber, "0", Closed(0, 1e6), nullptr, "",
     "lambda_u: adds lambda_u * |u_i|^2 / (M L^2) for every frame i >= 1 (M total mass, L "
     "bounding-box diagonal; |u|^2 / M is the mass-weighted mean squared modal displacement), "
     "keeping the deformation moderate so a task is met by moving, not by stretching."},
    {"regularizers.modal_velocity", T::kNumber, "0", Closed(0, 1e6), nullptr, "s^2",
     "lambda_du: adds lambda_du * |(u_i - u_{i-1}) / h|^2 / (M L^2) for every frame i >= 1, "
     "damping frame-to-frame jitter of the deformation."},
  };
}

}  // namespace deformplan
