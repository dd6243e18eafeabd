// Linear vibration modes of a small FEM model by a dense generalized eigensolve, K φ = λ M φ,
// for tests and benchmarks (the production path is the sparse shift-invert solver).
#ifndef DEFORMPLAN_TEST_TESTING_DENSE_MODES_H_
#define DEFORMPLAN_TEST_TESTING_DENSE_MODES_H_

#include <glog/logging.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "core/fem/fem.h"

namespace deformplan {
namespace testing {

struct DenseModes {
  Eigen::MatrixXd basis;        // 3V × r, M-orthonormal.
  Eigen::VectorXd eigenvalues;  // r, ascending λ = ω².
};

// The `count` lowest non-rigid modes (the six zero modes of a free body are dropped).
inline DenseModes ComputeDenseModes(const FemModel& fem, int count) {
  constexpr int kRigidModes = 6;
  const Eigen::MatrixXd k = Eigen::MatrixXd(fem.stiffness);
  const Eigen::MatrixXd m = Eigen::MatrixXd(fem.mass);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m);
  CHECK_EQ(solver.info(), Eigen::Success);
  CHECK_LE(kRigidModes + count, k.rows());
  return {solver.eigenvectors().middleCols(kRigidModes, count),
          solver.eigenvalues().segment(kRigidModes, count)};
}

}  // namespace testing
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_DENSE_MODES_H_
