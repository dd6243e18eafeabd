// Smooth displacement fields for benchmarks whose timing does not depend on the basis values
// (so they need not compute vibration modes): on a mesh normalized to the unit cube of its
// bounding box, the 9 monomials of degree 1 and 2 (x, y, z, x², xy, xz, y², yz, z²) times each
// of the 3 axes, 27 fields in all.
#ifndef DEFORMPLAN_TEST_TESTING_POLYNOMIAL_FIELDS_H_
#define DEFORMPLAN_TEST_TESTING_POLYNOMIAL_FIELDS_H_

#include <Eigen/Dense>
#include <vector>

namespace deformplan {
namespace testing_util {

// rest: 3 × V. Returns 3V × 27 (xyz interleaved per vertex); column 3 m + a is monomial m
// along axis a.
inline Eigen::MatrixXd PolynomialFields(const Eigen::Matrix3Xd& rest) {
  const int v = static_cast<int>(rest.cols());
  const Eigen::Vector3d lo = rest.rowwise().minCoeff(), hi = rest.rowwise().maxCoeff();
  Eigen::MatrixXd fields = Eigen::MatrixXd::Zero(3 * v, 27);
  for (int j = 0; j < v; ++j) {
    const Eigen::Vector3d x = (rest.col(j) - lo).cwiseQuotient(hi - lo);
    std::vector<double> monomials = {x[0], x[1], x[2]};
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) monomials.push_back(x[a] * x[b]);
    for (int m = 0; m < 9; ++m)
      for (int axis = 0; axis < 3; ++axis) fields(3 * j + axis, 3 * m + axis) = monomials[m];
  }
  return fields;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_POLYNOMIAL_FIELDS_H_
