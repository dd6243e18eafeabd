#include "core/mesh/box_tet_mesh.h"

#include <glog/logging.h>

namespace deformplan {

// Each row walks from corner 0 to corner 7 along the axes in one of the six orders; odd
// permutations have their middle corners swapped to keep a positive orientation.
const int kCubeTets[6][4] = {
    {0, 1, 3, 7},  // x, y, z
    {0, 2, 6, 7},  // y, z, x
    {0, 4, 5, 7},  // z, x, y
    {0, 5, 1, 7},  // x, z, y (odd)
    {0, 3, 2, 7},  // y, x, z (odd)
    {0, 6, 4, 7},  // z, y, x (odd)
};

TetMesh MakeBoxTetMesh(const Eigen::Vector3i& cells, const Eigen::Vector3d& size,
                       const Eigen::Vector3d& origin) {
  CHECK((cells.array() > 0).all()) << "cells must be positive, got " << cells.transpose();
  CHECK((size.array() > 0).all()) << "size must be positive, got " << size.transpose();
  const int nx = cells.x() + 1, ny = cells.y() + 1, nz = cells.z() + 1;
  auto vertex_index = [&](int i, int j, int k) { return i + nx * (j + ny * k); };

  TetMesh mesh;
  mesh.rest.resize(3, nx * ny * nz);
  const Eigen::Vector3d step = size.cwiseQuotient(cells.cast<double>());
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        mesh.rest.col(vertex_index(i, j, k)) =
            origin + Eigen::Vector3d(i, j, k).cwiseProduct(step);

  mesh.tets.resize(4, 6 * cells.prod());
  int t = 0;
  for (int k = 0; k < cells.z(); ++k)
    for (int j = 0; j < cells.y(); ++j)
      for (int i = 0; i < cells.x(); ++i)
        for (const auto& cube_tet : kCubeTets) {
          for (int c = 0; c < 4; ++c) {
            const int corner = cube_tet[c];
            mesh.tets(c, t) =
                vertex_index(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1));
          }
          ++t;
        }
  return mesh;
}

}  // namespace deformplan
