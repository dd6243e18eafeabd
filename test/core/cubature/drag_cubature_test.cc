#include "core/cubature/drag_cubature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "test/testing/box_swimmer.h"

namespace deformplan {
namespace {

constexpr double kTimeStep = 0.05;

FluidDrag FullDrag(const testing_util::BoxSwimmer& swimmer) {
  const auto drag = FluidDrag::Create(*swimmer.model, swimmer.patches.triangles,
                                      Eigen::VectorXd::Ones(swimmer.patches.num_patches()),
                                      FluidDragOptions(), kTimeStep);
  CHECK(drag.ok()) << drag.status().message();
  return drag.value();
}

DragPosePairs Pairs(const testing_util::BoxSwimmer& swimmer, int num, uint64_t seed) {
  DragPosePairOptions options;
  options.num_pairs = num;
  options.modal_scale = 0.2;
  options.modal_rate = 1.0;
  options.seed = seed;
  const auto pairs =
      SampleDragPosePairs(swimmer.model->layout(), swimmer.frequencies, kTimeStep, options);
  CHECK(pairs.ok()) << pairs.status().message();
  return pairs.value();
}

// The trained cubature keeps a fraction of the patches, and on held-out steps (another seed)
// its generalized drag, evaluated by FluidDrag::Evaluate on the kept patches alone, agrees
// with the full sum within the target accuracy. Training aims 20 % below the target: the
// greedy search stops as soon as the training error meets its tolerance, and the held-out
// error of such a fit is measured to run slightly above the training error (at a 5 % training
// tolerance, 4.9 % training vs 5.5 % held-out error on this body).
TEST(DragCubature, AgreesWithTheFullSumOnHeldOutSteps) {
  const testing_util::BoxSwimmer swimmer = testing_util::MakeBoxSwimmer({12, 3, 2}, 6);
  const FluidDrag full = FullDrag(swimmer);
  const DragPosePairs training = Pairs(swimmer, 400, 1), heldout = Pairs(swimmer, 40, 99);
  const double target = 0.05;
  CubatureOptions options;
  options.tolerance = 0.8 * target;
  options.method = CubatureMethod::kGreedyNnls;
  const StatusOr<DragCubature> cubature = TrainDragCubature(full, training, heldout, options);
  ASSERT_TRUE(cubature.ok()) << cubature.status().message();
  const CubatureResult& result = cubature.value().result;
  EXPECT_TRUE(result.reached_tolerance);
  EXPECT_LT(result.fraction, 0.5);
  EXPECT_EQ(cubature.value().drag.num_patches(), static_cast<int>(result.indices.size()));

  double squared = 0.0;
  for (int s = 0; s < heldout.num_pairs(); ++s) {
    Eigen::VectorXd q_full, q_cubature;
    full.Evaluate(heldout.next.col(s), heldout.now.col(s), &q_full, nullptr, nullptr);
    cubature.value().drag.Evaluate(heldout.next.col(s), heldout.now.col(s), &q_cubature, nullptr,
                                   nullptr);
    squared += (q_full - q_cubature).squaredNorm() / q_full.squaredNorm();
  }
  const double heldout_error = std::sqrt(squared / heldout.num_pairs());
  EXPECT_LE(heldout_error, target);
  EXPECT_NEAR(heldout_error, result.heldout_error, 1e-9);
  std::cout << "patches " << full.num_patches() << ", kept " << result.indices.size() << " ("
            << 100 * result.fraction << "%), train error " << result.train_error
            << ", held-out error " << heldout_error << "\n";
}

TEST(DragCubature, RejectsWeightedFullSumAndBadSamplingOptions) {
  const testing_util::BoxSwimmer swimmer = testing_util::MakeBoxSwimmer({4, 1, 1}, 2);
  const FluidDrag full = FullDrag(swimmer);
  const auto half = FluidDrag::Create(*swimmer.model, full.triangles(), 0.5 * full.weights(),
                                      full.options(), kTimeStep);
  ASSERT_TRUE(half.ok());
  const DragPosePairs pairs = Pairs(swimmer, 5, 1);
  EXPECT_FALSE(TrainDragCubature(half.value(), pairs, pairs, CubatureOptions()).ok());

  DragPosePairOptions options;
  std::string why;
  options.num_pairs = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("num_pairs"), std::string::npos);
  options = DragPosePairOptions();
  options.linear_speed = -1;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("linear_speed"), std::string::npos);
  EXPECT_FALSE(SampleDragPosePairs(swimmer.model->layout(), Eigen::VectorXd::Ones(5), kTimeStep,
                                   DragPosePairOptions())
                   .ok());
}

}  // namespace
}  // namespace deformplan
