// The UVs of the user's mesh file on an export's render surface (issue 14). The body file and
// its embedding keep the render surface's positions and triangles but no UVs, so an export
// reads the mesh file again, once (ExportPlan calls this once for all its formats), and
// checks first that it is still the file the body was made from.
#ifndef DEFORMPLAN_CORE_EXPORT_MESH_FILE_UVS_H_
#define DEFORMPLAN_CORE_EXPORT_MESH_FILE_UVS_H_

#include <cstdint>
#include <string>

#include "core/base/status.h"
#include "core/export/surface_animation.h"

namespace deformplan {

// Reads `path` with its UVs and attaches them to `animation` (AttachCornerUvs). `checksum` is
// the FileChecksum the body recorded of it (Body::source_mesh_checksum; 0: not recorded, not
// checked). True: attached; false: the file has no UVs (nothing wrong). An error, naming the
// file, when it cannot be read, when its bytes differ from `checksum` (it changed since the
// body was made, so its UVs may belong to another surface), or when its weld does not line up
// with the render surface; the animation is then left without UVs.
StatusOr<bool> AttachMeshFileUvs(const std::string& path, std::uint64_t checksum,
                                 SurfaceAnimation* animation);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_MESH_FILE_UVS_H_
