// Exact overlap test between a triangle and an axis-aligned box (separating axis theorem).
#ifndef DEFORMPLAN_CORE_MATH_TRIANGLE_BOX_OVERLAP_H_
#define DEFORMPLAN_CORE_MATH_TRIANGLE_BOX_OVERLAP_H_

#include <Eigen/Core>

namespace deformplan {

// True when the closed triangle (corners as the columns of `triangle`) and the closed box
// center ± half_size share a point; touching counts as overlap. Tests the 13 candidate
// separating axes: the box normals, the triangle normal and the 9 edge × edge directions.
bool TriangleOverlapsBox(const Eigen::Matrix3d& triangle, const Eigen::Vector3d& center,
                         const Eigen::Vector3d& half_size);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MATH_TRIANGLE_BOX_OVERLAP_H_
