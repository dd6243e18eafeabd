#include "core/cubature/rs_cubature.h"

#include <glog/logging.h>

#include <utility>

namespace deformplan {

ReconstructionCubatureSamples::ReconstructionCubatureSamples(const RsFastPath& path,
                                                             Eigen::MatrixXd poses)
    : path_(path), poses_(std::move(poses)) {
  CHECK_EQ(poses_.rows(), path_.num_modes());
  CHECK_GT(poses_.cols(), 0);
}

void ReconstructionCubatureSamples::Contributions(int sample,
                                                  Eigen::MatrixXd* contributions) const {
  path_.ElementContributions(poses_.col(sample), contributions);
}

}  // namespace deformplan
