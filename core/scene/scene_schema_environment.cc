// What the body interacts with: the ground, obstacles, friction and a fluid.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> EnvironmentSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"environment", T::kObject, nullptr, Any(), nullptr, "", "What the body interacts with."},
    {"environment.ground", T::kObject, nullptr, Any(), nullptr, "",
     "The ground half-space {x : n.x <= height}."},
    {"environment.ground.enabled", T::kBool, "true", Any(), nullptr, "", "Whether there is a ground."},
    {"environment.ground.height", T::kNumber, "0", Length(), nullptr, "m",
     "Offset of the ground plane along its unit normal."},
    {"environment.ground.normal", T::kVector3, "[0, 0, 1]", Rate(), nullptr, "",
     "Up direction of the ground; non-zero, normalized on use."},
    {"environment.obstacles", T::kObjectArray, "[]", Any(), nullptr, "",
     "Static closed obstacle or terrain meshes."},
    {"environment.obstacles[].mesh", T::kFile, nullptr, Any(), nullptr, "",
     "Closed, outward-oriented surface mesh."},
    {"environment.obstacles[].translation", T::kVector3, "[0, 0, 0]", Length(), nullptr, "m",
     "Pose: x = R (scale * x_mesh) + translation."},
    {"environment.obstacles[].rotation", T::kVector3, "[0, 0, 0]", Angle(), nullptr, "rad",
     "Pose rotation as a rotation vector (axis * angle)."},
    {"environment.obstacles[].euler_deg", T::kVector3, "[0, 0, 0]", Closed(-360, 360), nullptr,
     "deg", "Alternative to rotation: angles about x, y, z applied in that order (R = Rz Ry Rx)."},
    {"environment.obstacles[].scale", T::kVector3, "[1, 1, 1]", Scale(), nullptr, "",
     "Per-axis scale of the mesh."},
    {"environment.friction", T::kNumber, "0.7", OpenClosed(0, 100), nullptr, "",
     "Coulomb friction coefficient mu of every contact (> 0: a frictionless cone has no "
     "interior for the contact-force solver)."},
    {"environment.fluid", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "A fluid around the body (swimming): drag replaces free contact forces."},
    {"environment.fluid.density", T::kNumber, "1000", Closed(1e-3, 1e5), nullptr, "kg/m^3",
     "Fluid density."},
    {"environment.fluid.velocity", T::kVector3, "[0, 0, 0]", Rate(), nullptr, "m/s",
     "Uniform fluid velocity."},
  };
}

}  // namespace deformplan
