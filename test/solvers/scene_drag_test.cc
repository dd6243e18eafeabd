#include "solvers/scene_drag.h"

#include <gtest/gtest.h>

#include "test/testing/box_swimmer.h"

namespace deformplan {
namespace {

constexpr double kTimeStep = 0.05;

struct Fixture {
  testing_util::BoxSwimmer swimmer = testing_util::MakeBoxSwimmer({12, 3, 2}, 6);
  FluidDrag full = FluidDrag::Create(*swimmer.model, swimmer.patches.triangles,
                                     Eigen::VectorXd::Ones(swimmer.patches.num_patches()),
                                     FluidDragOptions(), kTimeStep)
                       .value();
  StatusOr<SceneDrag> Build(const SceneDragOptions& options) const {
    return BuildSceneDrag(full, swimmer.model->centred_rest(), swimmer.model->basis(),
                          swimmer.frequencies.cwiseAbs2(), options);
  }
};

TEST(SceneDrag, FullSumKeepsEveryPatchWithUnitWeight) {
  const Fixture f;
  SceneDragOptions options;
  options.sum = DragSum::kFull;
  const StatusOr<SceneDrag> drag = f.Build(options);
  ASSERT_TRUE(drag.ok()) << drag.status().message();
  EXPECT_EQ(drag.value().drag.num_patches(), f.full.num_patches());
  EXPECT_TRUE((drag.value().drag.weights().array() == 1.0).all());
  EXPECT_FALSE(drag.value().trained.has_value());
}

// The default keeps a subset whose held-out error (steps of another seed) meets the 5 %
// accuracy the drag cubature is asked for.
TEST(SceneDrag, CubatureKeepsASubsetWithinFivePercentOnHeldOutSteps) {
  const Fixture f;
  const StatusOr<SceneDrag> drag = f.Build(SceneDragOptions());
  ASSERT_TRUE(drag.ok()) << drag.status().message();
  ASSERT_TRUE(drag.value().trained.has_value());
  EXPECT_LT(drag.value().drag.num_patches(), f.full.num_patches());
  EXPECT_EQ(static_cast<size_t>(drag.value().drag.num_patches()),
            drag.value().trained->indices.size());
  EXPECT_LE(drag.value().trained->heldout_error, 0.05);
}

TEST(SceneDrag, RejectsInvalidOptions) {
  const Fixture f;
  SceneDragOptions options;
  options.training_pairs = 0;
  EXPECT_FALSE(f.Build(options).ok());
  options = SceneDragOptions();
  options.pose_amplitude = 0;
  EXPECT_FALSE(f.Build(options).ok());
  EXPECT_FALSE(ParseDragSum("most").ok());
  EXPECT_EQ(ParseDragSum("full").value(), DragSum::kFull);
}

}  // namespace
}  // namespace deformplan
