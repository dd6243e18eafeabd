// Closest point on a triangle: the exact geometric kernel behind every BVH distance query.
#ifndef DEFORMPLAN_CORE_MATH_TRIANGLE_DISTANCE_H_
#define DEFORMPLAN_CORE_MATH_TRIANGLE_DISTANCE_H_

#include <Eigen/Core>

namespace deformplan {

struct TriangleClosestPoint {
  Eigen::Vector3d point;        // Closest point on the triangle, same units as the input.
  Eigen::Vector3d barycentric;  // Weights of corners a, b, c (≥ 0, sum 1): point = Σ w_k x_k.
  double squared_distance = 0;  // |query − point|².
};

// The point of triangle (a, b, c) closest to `x`, found by classifying `x` into the Voronoi
// region of a corner, an edge or the face. Degenerate (zero-area) triangles are handled: the
// result is then the closest point on their longest edge.
TriangleClosestPoint ClosestPointOnTriangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MATH_TRIANGLE_DISTANCE_H_
