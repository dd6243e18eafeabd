// Giving an imported body its real size. Model files rarely carry units (OBJ, STL, 3DS have
// none), so the user states the size they want and the mesh is scaled uniformly to match.
#ifndef DEFORMPLAN_CORE_MESH_MESH_UNITS_H_
#define DEFORMPLAN_CORE_MESH_MESH_UNITS_H_

#include <string>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

struct MeshScaleOptions {
  enum class Mode {
    kKeep,            // Use the file's coordinates as meters.
    kUniformScale,    // Multiply every coordinate by `uniform_scale`.
    kTargetHeight,    // Scale so the extent along `height_axis` is `target_height_m`.
    kTargetDiagonal,  // Scale so the bounding-box diagonal is `target_diagonal_m`.
  };
  Mode mode = Mode::kKeep;
  double uniform_scale = 1.0;      // Used by kUniformScale; > 0 (e.g. 0.001 for millimetres).
  double target_height_m = 1.0;    // Used by kTargetHeight; > 0, meters.
  int height_axis = 2;             // Used by kTargetHeight; 0 = x, 1 = y, 2 = z.
  double target_diagonal_m = 1.0;  // Used by kTargetDiagonal; > 0, meters.

  bool IsValid(std::string* why) const;
};

// The factor `options` asks for on `mesh`. Errors if the options are invalid or the mesh has no
// extent to measure (no vertices, or zero height / diagonal).
StatusOr<double> ComputeMeshScale(const SurfaceMesh& mesh, const MeshScaleOptions& options);

// Scales `mesh` about the origin by ComputeMeshScale and returns the factor applied; on error
// the mesh is unchanged. Scaling about the origin keeps the file's placement of the body.
StatusOr<double> ApplyMeshScale(const MeshScaleOptions& options, SurfaceMesh* mesh);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_MESH_UNITS_H_
