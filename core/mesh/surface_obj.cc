#include "core/mesh/surface_obj.h"

#include <glog/logging.h>

#include <iomanip>
#include <sstream>

namespace deformplan {

std::string SurfaceMeshToObj(const SurfaceMesh& mesh, const std::string& header,
                             const Eigen::Matrix3Xd* normals) {
  return SurfaceMeshToObj(mesh, header, normals, ObjUvs());
}

std::string SurfaceMeshToObj(const SurfaceMesh& mesh, const std::string& header,
                             const Eigen::Matrix3Xd* normals, const ObjUvs& uvs) {
  CHECK(normals == nullptr || normals->cols() == mesh.num_vertices())
      << "one normal per vertex: " << normals->cols() << " for " << mesh.num_vertices();
  CHECK_EQ(uvs.uvs == nullptr, uvs.corners == nullptr);
  CHECK(uvs.corners == nullptr || uvs.corners->cols() == mesh.num_triangles())
      << "UV corners for " << uvs.corners->cols() << " of " << mesh.num_triangles()
      << " triangles";
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << std::setprecision(9);
  for (int j = 0; j < mesh.num_vertices(); ++j)
    out << "v " << mesh.vertices(0, j) << " " << mesh.vertices(1, j) << " " << mesh.vertices(2, j)
        << "\n";
  if (uvs.uvs != nullptr)
    for (Eigen::Index t = 0; t < uvs.uvs->cols(); ++t)
      out << "vt " << (*uvs.uvs)(0, t) << " " << (*uvs.uvs)(1, t) << "\n";
  if (normals != nullptr)
    for (int j = 0; j < mesh.num_vertices(); ++j)
      out << "vn " << (*normals)(0, j) << " " << (*normals)(1, j) << " " << (*normals)(2, j)
          << "\n";
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    out << "f";
    for (int k = 0; k < 3; ++k) {
      const int index = mesh.triangles(k, f) + 1;
      out << " " << index;
      if (uvs.corners != nullptr) out << "/" << (*uvs.corners)(k, f) + 1;
      if (normals != nullptr) out << (uvs.corners != nullptr ? "/" : "//") << index;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace deformplan
