#include "residuals/contact_shuffle_residual.h"

#include <gtest/gtest.h>

#include "test/testing/cost_function_checker.h"
#include "test/testing/small_linear_model.h"

namespace deformplan {
namespace {

TEST(ContactShuffleResidual, JacobiansMatchFiniteDifferences) {
  const auto model = testing_util::MakeSmallLinearModel();
  std::mt19937 rng(4);
  const Eigen::Vector3d normal = Eigen::Vector3d(0.2, 0.1, 1.0).normalized();
  ContactShuffleResidual residual(*model, 7, normal, 2.5, 0.04, 3.0);
  for (int trial = 0; trial < 3; ++trial)
    testing_util::ExpectJacobiansMatchFiniteDifferences(
        residual, {testing_util::RandomVector(model->dof(), 0.4, &rng),
                   testing_util::RandomVector(model->dof(), 0.4, &rng)});
}

// Sliding 1 cm along x in h = 0.1 s under |f| = 2 and λ = 9: r = 3 · 2 · 0.1 m/s along x;
// lifting off along the normal is not sliding.
TEST(ContactShuffleResidual, MeasuresOnlyTangentialSlip) {
  const auto model = testing_util::MakeSmallLinearModel();
  ContactShuffleResidual residual(*model, 3, Eigen::Vector3d::UnitZ(), 2.0, 0.1, 9.0);
  const Eigen::VectorXd now = testing_util::RigidPose(*model, {0, 0, 0.1}, Eigen::Vector3d::Zero());
  const Eigen::VectorXd slid = testing_util::RigidPose(*model, {0.01, 0, 0.3}, Eigen::Vector3d::Zero());
  Eigen::Vector3d r;
  const double* blocks[] = {slid.data(), now.data()};
  ASSERT_TRUE(residual.Evaluate(blocks, r.data(), nullptr));
  EXPECT_NEAR(r[0], 3.0 * 2.0 * 0.1, 1e-12);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
}

}  // namespace
}  // namespace deformplan
