#include "core/mesh/tetrahedralize.h"

#include <glog/logging.h>

namespace deformplan {
namespace {

StatusOr<TetMesh> Mesh(const SurfaceMesh& surface, const TetrahedralizeOptions& options,
                       TetrahedralizeResult* result) {
  switch (options.method) {
    case TetMethod::kVoxel:
      return VoxelTetrahedralize(surface, options.voxel, &result->voxel);
    case TetMethod::kTetGen:
#ifdef DEFORMPLAN_WITH_TETGEN
      return TetGenTetrahedralize(surface, options.tetgen);
#else
      LOG(FATAL) << "TetrahedralizeOptions::IsValid admits kTetGen without TetGen";
#endif
  }
  LOG(FATAL) << "unknown TetMethod " << static_cast<int>(options.method);
}

}  // namespace

const char* TetMethodName(TetMethod method) {
  switch (method) {
    case TetMethod::kVoxel:
      return "voxel";
    case TetMethod::kTetGen:
      return "tetgen";
  }
  LOG(FATAL) << "unknown TetMethod " << static_cast<int>(method);
}

StatusOr<TetMethod> ParseTetMethod(const std::string& name) {
  for (TetMethod method : {TetMethod::kVoxel, TetMethod::kTetGen}) {
    if (name == TetMethodName(method)) return method;
  }
  return Status::Error("unknown tet method \"" + name + "\" (expected voxel or tetgen)");
}

bool TetrahedralizeOptions::IsValid(std::string* why) const {
  if (method == TetMethod::kTetGen && !kTetGenAvailable) {
    *why =
        "TetrahedralizeOptions.method = tetgen, but this build has no TetGen "
        "(configure with -DDEFORMPLAN_WITH_TETGEN=ON)";
    return false;
  }
  return voxel.IsValid(why) && tetgen.IsValid(why) && embedding.IsValid(why);
}

StatusOr<TetrahedralizeResult> Tetrahedralize(const SurfaceMesh& surface,
                                              const TetrahedralizeOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  TetrahedralizeResult result;
  StatusOr<TetMesh> mesh = Mesh(surface, options, &result);
  if (!mesh.ok()) return mesh.status();
  result.mesh = std::move(mesh).value();
  StatusOr<SurfaceEmbedding> embedding =
      EmbedSurface(result.mesh, surface, options.embedding, &result.embedding_report);
  if (!embedding.ok()) return embedding.status();
  result.embedding = std::move(embedding).value();
  return result;
}

}  // namespace deformplan
