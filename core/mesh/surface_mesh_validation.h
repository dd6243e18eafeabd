// Structural checks of a user's SurfaceMesh before any algorithm indexes into it.
#ifndef DEFORMPLAN_CORE_MESH_SURFACE_MESH_VALIDATION_H_
#define DEFORMPLAN_CORE_MESH_SURFACE_MESH_VALIDATION_H_

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

// Ok when the mesh has at least one triangle, every corner index is in [0, V) and every
// vertex coordinate is finite; otherwise an error naming the first offending entry.
Status ValidateSurfaceMesh(const SurfaceMesh& surface);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_SURFACE_MESH_VALIDATION_H_
