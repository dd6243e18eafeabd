// Seeded random test data. Entries are uniform in [-scale, scale] (scale 1 is the range of
// Eigen's ::Random()), drawn from a std::mt19937 the test owns: a test's values then depend on
// its seed only. Eigen's ::Random() draws from std::rand's process-wide state instead, so its
// values change with the tests that ran before in the same binary (or need a std::srand).
#ifndef DEFORMPLAN_TEST_TESTING_SEEDED_RANDOM_H_
#define DEFORMPLAN_TEST_TESTING_SEEDED_RANDOM_H_

#include <random>

#include <Eigen/Core>

namespace deformplan {
namespace testing_util {

// rows × cols, entries uniform in [-scale, scale], drawn column by column.
inline Eigen::MatrixXd RandomUniformMatrix(Eigen::Index rows, Eigen::Index cols, double scale,
                                           std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = uniform(*rng);
  return m;
}

// A vector of `size` entries uniform in [-scale, scale].
inline Eigen::VectorXd RandomVector(int size, double scale, std::mt19937* rng) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) v[k] = uniform(*rng);
  return v;
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_SEEDED_RANDOM_H_
