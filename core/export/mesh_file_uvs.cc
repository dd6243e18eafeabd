#include "core/export/mesh_file_uvs.h"

#include <glog/logging.h>

#include "core/base/binary_io.h"
#include "core/export/surface_uvs.h"
#include "core/mesh/mesh_import.h"

namespace deformplan {

StatusOr<bool> AttachMeshFileUvs(const std::string& path, std::uint64_t checksum,
                                 SurfaceAnimation* animation) {
  CHECK(animation != nullptr);
  const std::string what = "the body's mesh '" + path + "'";
  StatusOr<std::uint64_t> bytes = FileChecksum(path);
  if (!bytes.ok()) return Status::Error(what + " cannot be read: " + bytes.status().message());
  if (checksum != 0 && bytes.value() != checksum)
    return Status::Error(what + " changed since the body was made (its bytes differ)");
  MeshImportOptions import;
  import.keep_uvs = true;
  StatusOr<ImportedMesh> mesh = ImportSurfaceMesh(path, import);
  if (!mesh.ok()) return Status::Error(what + ": " + mesh.status().message());
  if (mesh.value().corner_uvs.cols() == 0) return false;
  if (Status attached = AttachCornerUvs(mesh.value(), animation); !attached.ok())
    return Status::Error(what + ": " + attached.message());
  return true;
}

}  // namespace deformplan
