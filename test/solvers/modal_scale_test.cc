#include "solvers/modal_scale.h"

#include <gtest/gtest.h>

#include "test/testing/box_swimmer.h"

namespace deformplan {
namespace {

// FEM modes are mass-orthonormal (Uᵀ M U = I), so a unit of u_k moves the mass-weighted RMS
// vertex 1/√M, its stiffness is the eigenvalue ω_k² and its frequency ω_k.
TEST(ModalScales, MassNormalizedModesGiveTheirEigenvalues) {
  const testing_util::BoxSwimmer swimmer = testing_util::MakeBoxSwimmer({6, 2, 2}, 4);
  const ReducedModel& model = *swimmer.model;
  const ModalScales scales = ComputeModalScales(model, Eigen::VectorXd::Zero(model.dof()));
  const double inverse_root_mass = 1.0 / std::sqrt(model.total_mass());
  for (int k = 0; k < model.num_modes(); ++k) {
    EXPECT_NEAR(scales.displacement[k], inverse_root_mass, 1e-9 * inverse_root_mass) << k;
    const double omega = swimmer.frequencies[k];
    EXPECT_NEAR(scales.stiffness[k], omega * omega, 1e-8 * omega * omega) << k;
    EXPECT_NEAR(scales.frequency[k], omega, 1e-8 * omega) << k;
  }
}

// The scales do not depend on where the body is or how it is turned.
TEST(ModalScales, AreTheSameAtAnyRigidPose) {
  const testing_util::BoxSwimmer swimmer = testing_util::MakeBoxSwimmer({6, 2, 2}, 4);
  const ReducedModel& model = *swimmer.model;
  Eigen::VectorXd moved = Eigen::VectorXd::Zero(model.dof());
  moved.segment<3>(model.layout().c()) << 1.0, -2.0, 0.5;
  moved.segment<3>(model.layout().w()) << 0.3, -0.2, 1.1;
  const ModalScales at_rest = ComputeModalScales(model, Eigen::VectorXd::Zero(model.dof()));
  const ModalScales there = ComputeModalScales(model, moved);
  EXPECT_LT((at_rest.displacement - there.displacement).norm(), 1e-9 * at_rest.displacement.norm());
  EXPECT_LT((at_rest.stiffness - there.stiffness).norm(), 1e-8 * at_rest.stiffness.norm());
}

}  // namespace
}  // namespace deformplan
