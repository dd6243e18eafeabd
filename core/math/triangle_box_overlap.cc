#include "core/math/triangle_box_overlap.h"

#include <algorithm>

#include <Eigen/Geometry>

namespace deformplan {
namespace {

// True when `axis` separates the triangle (corners relative to the box center) from the box.
bool Separates(const Eigen::Vector3d& axis, const Eigen::Matrix3d& corners,
               const Eigen::Vector3d& half_size) {
  const Eigen::Vector3d p = corners.transpose() * axis;
  const double r = half_size.dot(axis.cwiseAbs());
  return p.minCoeff() > r || p.maxCoeff() < -r;
}

}  // namespace

bool TriangleOverlapsBox(const Eigen::Matrix3d& triangle, const Eigen::Vector3d& center,
                         const Eigen::Vector3d& half_size) {
  const Eigen::Matrix3d corners = triangle.colwise() - center;
  for (int axis = 0; axis < 3; ++axis) {
    if (Separates(Eigen::Vector3d::Unit(axis), corners, half_size)) return false;
  }
  const Eigen::Vector3d e0 = corners.col(1) - corners.col(0);
  const Eigen::Vector3d e1 = corners.col(2) - corners.col(1);
  const Eigen::Vector3d e2 = corners.col(0) - corners.col(2);
  if (Separates(e0.cross(e1), corners, half_size)) return false;
  for (const Eigen::Vector3d& edge : {e0, e1, e2}) {
    for (int axis = 0; axis < 3; ++axis) {
      if (Separates(Eigen::Vector3d::Unit(axis).cross(edge), corners, half_size)) return false;
    }
  }
  return true;
}

}  // namespace deformplan
