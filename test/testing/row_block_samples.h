// Rows [begin, begin + size) of a cubature sample set, so that a set's error can be measured
// on one block of a generalized force (its u, c or w rows).
#ifndef DEFORMPLAN_TEST_TESTING_ROW_BLOCK_SAMPLES_H_
#define DEFORMPLAN_TEST_TESTING_ROW_BLOCK_SAMPLES_H_

#include <glog/logging.h>

#include <Eigen/Core>

#include "core/cubature/cubature.h"

namespace deformplan {
namespace testing_util {

class RowBlockSamples final : public CubatureSamples {
 public:
  // `all` must outlive this object.
  RowBlockSamples(const CubatureSamples& all, int begin, int size)
      : all_(all), begin_(begin), size_(size) {
    CHECK(begin >= 0 && size > 0 && begin + size <= all.dimension());
  }
  int num_items() const override { return all_.num_items(); }
  int num_samples() const override { return all_.num_samples(); }
  int dimension() const override { return size_; }
  void Contributions(int sample, Eigen::MatrixXd* contributions) const override {
    Eigen::MatrixXd g;
    all_.Contributions(sample, &g);
    *contributions = g.middleRows(begin_, size_);
  }

 private:
  const CubatureSamples& all_;
  int begin_, size_;
};

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_ROW_BLOCK_SAMPLES_H_
