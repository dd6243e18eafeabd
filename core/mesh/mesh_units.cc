#include "core/mesh/mesh_units.h"

#include <glog/logging.h>

#include <cmath>
#include <sstream>

namespace deformplan {
namespace {

// A scale is usable if it is positive and finite.
bool IsPositiveFinite(double v) { return std::isfinite(v) && v > 0; }

std::string Describe(const char* field, double value, const char* rule) {
  std::ostringstream out;
  out << "MeshScaleOptions." << field << " must be " << rule << ", got " << value;
  return out.str();
}

}  // namespace

bool MeshScaleOptions::IsValid(std::string* why) const {
  switch (mode) {
    case Mode::kKeep:
      return true;
    case Mode::kUniformScale:
      if (IsPositiveFinite(uniform_scale)) return true;
      *why = Describe("uniform_scale", uniform_scale, "positive and finite");
      return false;
    case Mode::kTargetHeight:
      if (height_axis < 0 || height_axis > 2) {
        *why = Describe("height_axis", height_axis, "0 (x), 1 (y) or 2 (z)");
        return false;
      }
      if (IsPositiveFinite(target_height_m)) return true;
      *why = Describe("target_height_m", target_height_m, "positive and finite");
      return false;
    case Mode::kTargetDiagonal:
      if (IsPositiveFinite(target_diagonal_m)) return true;
      *why = Describe("target_diagonal_m", target_diagonal_m, "positive and finite");
      return false;
  }
  LOG(FATAL) << "unknown MeshScaleOptions::Mode " << static_cast<int>(mode);
}

StatusOr<double> ComputeMeshScale(const SurfaceMesh& mesh, const MeshScaleOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  if (options.mode == MeshScaleOptions::Mode::kKeep) return 1.0;
  if (options.mode == MeshScaleOptions::Mode::kUniformScale) return options.uniform_scale;
  if (mesh.num_vertices() == 0) return Status::Error("cannot size a mesh without vertices");

  const Eigen::Vector3d extent =
      mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff();
  const bool by_height = options.mode == MeshScaleOptions::Mode::kTargetHeight;
  const double measured = by_height ? extent[options.height_axis] : extent.norm();
  const double target = by_height ? options.target_height_m : options.target_diagonal_m;
  if (!IsPositiveFinite(measured)) {
    std::ostringstream out;
    out << "cannot scale to a target " << (by_height ? "height" : "diagonal")
        << ": the mesh's measured " << (by_height ? "height along axis " : "diagonal");
    if (by_height) out << options.height_axis;
    out << " is " << measured;
    return Status::Error(out.str());
  }
  return target / measured;
}

StatusOr<double> ApplyMeshScale(const MeshScaleOptions& options, SurfaceMesh* mesh) {
  StatusOr<double> scale = ComputeMeshScale(*mesh, options);
  if (scale.ok()) mesh->vertices *= scale.value();
  return scale;
}

}  // namespace deformplan
