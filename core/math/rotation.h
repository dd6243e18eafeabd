// Rotation vectors: the exp map R(w) = exp([w]×) with its first and second derivatives, the
// log map, and unwrapping of rotation-vector sequences so long (rolling) trajectories stay
// continuous.
#ifndef DEFORMPLAN_CORE_MATH_ROTATION_H_
#define DEFORMPLAN_CORE_MATH_ROTATION_H_

#include <array>

#include <Eigen/Core>

namespace deformplan {

// [w]×: the 3 × 3 skew matrix with [w]× x = w × x.
Eigen::Matrix3d Skew(const Eigen::Vector3d& w);

// R(w) = exp([w]×) (Rodrigues' formula).
Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& w);

// R(w) and, on request, its derivatives. Accurate to round-off for every w, including w = 0
// (series below |w| = 1, closed forms above).
struct RotationJet {
  Eigen::Matrix3d rotation;                           // R(w).
  std::array<Eigen::Matrix3d, 3> first;               // ∂R/∂w_k, if order ≥ 1.
  std::array<std::array<Eigen::Matrix3d, 3>, 3> second;  // ∂²R/∂w_k∂w_l (symmetric), if order 2.
};

// Fills `jet` up to derivative `order` ∈ {0, 1, 2}; higher-order fields are left untouched.
void EvaluateRotation(const Eigen::Vector3d& w, int order, RotationJet* jet);

// The rotation vector of a rotation matrix, with |w| ≤ π.
Eigen::Vector3d RotationVectorFromMatrix(const Eigen::Matrix3d& rotation);

// The rotation vector equivalent to `w` (same R) closest to `reference`. The equivalents of w
// are ŵ (|w| + 2πk), k ∈ Z; for w = 0 any vector of length 2πk is one.
Eigen::Vector3d NearestEquivalentRotationVector(const Eigen::Vector3d& w,
                                                const Eigen::Vector3d& reference);

// Rewrites each column of a 3 × T sequence of rotation vectors as the equivalent closest to
// the previous (already unwrapped) column, so a body rolling through many turns gets a
// continuous w instead of jumps of 2π (as from RotationVectorFromMatrix per frame).
// Caveat: at |w| = 2πk (k ≥ 1) ∂R/∂w loses rank in the directions perpendicular to w, so an
// unwrapped w passing such a shell gives a locally rank-deficient Jacobian; solvers work on
// re-anchored frames instead and unwrap only what they return (core/model/frame_rotations.h).
void UnwrapRotationVectors(Eigen::Matrix3Xd* rotation_vectors);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MATH_ROTATION_H_
