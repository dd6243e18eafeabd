// A hand-made SurfaceAnimation for the exporters' tests: a tetrahedron (4 vertices, 4 faces)
// translated and stretched differently in every frame, so that frames cannot be confused.
#ifndef DEFORMPLAN_TEST_TESTING_TINY_ANIMATION_H_
#define DEFORMPLAN_TEST_TESTING_TINY_ANIMATION_H_

#include <Eigen/Core>

#include "core/export/surface_animation.h"

namespace deformplan {
namespace testing_util {

inline SurfaceAnimation MakeTinyAnimation(int num_frames) {
  SurfaceAnimation animation;
  animation.rest.resize(3, 4);
  animation.rest << 0, 0.2, 0, 0,  //
      0, 0, 0.2, 0,                //
      0, 0, 0, 0.2;
  animation.triangles.resize(3, 4);
  animation.triangles << 0, 0, 0, 1,  //
      2, 1, 3, 2,                     //
      1, 3, 2, 3;
  for (int i = 0; i < num_frames; ++i) {
    Eigen::Matrix3Xd x = animation.rest;
    x.row(2) *= 1.0 + 0.1 * i;
    x.colwise() += Eigen::Vector3d(0.05 * i, -0.01 * i * i, 0.3 + 0.02 * i);
    animation.positions.push_back(x);
    Eigen::Matrix3Xd n = x;
    n.colwise() -= x.rowwise().mean();
    n.colwise().normalize();
    animation.normals.push_back(n);
  }
  return animation;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_TINY_ANIMATION_H_
