#include "core/mesh/surface_obj.h"

#include <iomanip>
#include <sstream>

namespace deformplan {

std::string SurfaceMeshToObj(const SurfaceMesh& mesh, const std::string& header) {
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << std::setprecision(9);
  for (int j = 0; j < mesh.num_vertices(); ++j)
    out << "v " << mesh.vertices(0, j) << " " << mesh.vertices(1, j) << " " << mesh.vertices(2, j)
        << "\n";
  for (int f = 0; f < mesh.num_triangles(); ++f)
    out << "f " << mesh.triangles(0, f) + 1 << " " << mesh.triangles(1, f) + 1 << " "
        << mesh.triangles(2, f) + 1 << "\n";
  return out.str();
}

}  // namespace deformplan
