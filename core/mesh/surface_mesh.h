// A triangle surface: the render mesh a user supplies, after import and welding.
#ifndef DEFORMPLAN_CORE_MESH_SURFACE_MESH_H_
#define DEFORMPLAN_CORE_MESH_SURFACE_MESH_H_

#include <Eigen/Core>

namespace deformplan {

struct SurfaceMesh {
  Eigen::Matrix3Xd vertices;   // 3 × V positions, meters.
  Eigen::Matrix3Xi triangles;  // 3 × F vertex indices, counter-clockwise seen from outside.

  int num_vertices() const { return static_cast<int>(vertices.cols()); }
  int num_triangles() const { return static_cast<int>(triangles.cols()); }
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_SURFACE_MESH_H_
