#include "solvers/stroke_controller.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

namespace deformplan {
namespace {

ModalScales TwoModeScales() {
  ModalScales scales;
  scales.displacement = Eigen::Vector2d(0.02, 0.05);
  scales.stiffness = Eigen::Vector2d(300.0, 40.0);
  scales.frequency = Eigen::Vector2d(5.0, 2.0);
  return scales;
}

Dmp TwoOutputDmp() {
  DmpShape shape;
  shape.num_neurons = 10;
  shape.num_outputs = 2;
  return Dmp(shape);
}

TEST(StrokeProfile, RisesFastAndFallsSlowly) {
  EXPECT_DOUBLE_EQ(StrokeProfile(0.0, 0.25), -1.0);
  EXPECT_DOUBLE_EQ(StrokeProfile(0.25 * 2 * M_PI, 0.25), 1.0);
  EXPECT_NEAR(StrokeProfile(0.125 * 2 * M_PI, 0.25), 0.0, 1e-12);
  EXPECT_NEAR(StrokeProfile(0.625 * 2 * M_PI, 0.25), 0.0, 1e-12);
  EXPECT_NEAR(StrokeProfile(2 * M_PI + 0.1, 0.25), StrokeProfile(0.1, 0.25), 1e-12);
  EXPECT_NEAR(StrokeProfile(-0.1, 0.25), StrokeProfile(2 * M_PI - 0.1, 0.25), 1e-12);
}

// The fitted D(t) follows q_k = K_kk (a L / d_k) s(φ): its extremes are near ± that force, the
// power stroke climbs faster than the recovery falls, and an undriven mode gets no force.
TEST(StrokeController, FitsTheAsymmetricStrokeOfTheDrivenMode) {
  const Dmp dmp = TwoOutputDmp();
  const ModalScales scales = TwoModeScales();
  StrokeOptions options;
  options.period = 2.0;
  options.power_fraction = 0.25;
  options.amplitude = 0.1;
  options.modes = {1};
  options.inertial = false;  // q = K u: the wave itself, in newtons.
  const double body_size = 0.5;
  const Eigen::VectorXd w = StrokeControllerParameters(dmp, scales, body_size, options);
  EXPECT_DOUBLE_EQ(dmp.Tau(w), 2.0);
  const double force = 40.0 * 0.1 * body_size / 0.05;
  double max_q = -1e300, min_q = 1e300, max_rise = 0, max_fall = 0;
  for (int s = 0; s < 200; ++s) {
    const double t = 2.0 * s / 200;
    const Eigen::VectorXd q = dmp.Value(w, t);
    EXPECT_EQ(q[0], 0.0) << t;
    max_q = std::max(max_q, q[1]);
    min_q = std::min(min_q, q[1]);
    const double rate = dmp.TimeDerivative(w, t)[1];
    max_rise = std::max(max_rise, rate);
    max_fall = std::max(max_fall, -rate);
  }
  EXPECT_NEAR(max_q, force, 0.15 * force);
  EXPECT_NEAR(min_q, -force, 0.15 * force);
  // The ideal wave climbs 2F in τ/4 and falls 2F in 3τ/4: three times slower.
  EXPECT_GT(max_rise, 2.0 * max_fall);
}

// The inertial stroke adds M_k ü_k (M_k = K_kk / ω_k²) to the quasi-static one: their
// difference is M_k times the second time derivative of the quasi-static u = D / K_kk, here by
// central differences of the DMP, up to the fit of ü in the DMP's basis.
TEST(StrokeController, InertialStrokeAddsTheModalInertia) {
  const Dmp dmp = TwoOutputDmp();
  const ModalScales scales = TwoModeScales();
  StrokeOptions options;
  options.period = 1.0;
  options.modes = {0};
  options.inertial = false;
  const Eigen::VectorXd quasi_static = StrokeControllerParameters(dmp, scales, 1.0, options);
  options.inertial = true;
  const Eigen::VectorXd inertial = StrokeControllerParameters(dmp, scales, 1.0, options);
  const double modal_mass = 300.0 / 25.0;
  const double dt = 1e-3;
  double error = 0, size = 0;
  for (int s = 0; s < 100; ++s) {
    const double t = s / 100.0;
    const double u_dd = (dmp.Value(quasi_static, t + dt)[0] - 2 * dmp.Value(quasi_static, t)[0] +
                         dmp.Value(quasi_static, t - dt)[0]) / (300.0 * dt * dt);
    const double added = dmp.Value(inertial, t)[0] - dmp.Value(quasi_static, t)[0];
    error += std::pow(added - modal_mass * u_dd, 2);
    size += std::pow(modal_mass * u_dd, 2);
  }
  std::cout << "relative RMS error of the inertial force " << std::sqrt(error / size) << "\n";
  EXPECT_LT(std::sqrt(error / size), 0.2);
}

// A phase step delays the second mode's stroke: its D is the first's shifted by phase_step.
TEST(StrokeController, PhaseStepDelaysTheNextMode) {
  const Dmp dmp = TwoOutputDmp();
  ModalScales scales = TwoModeScales();
  scales.stiffness[1] = 300.0;
  scales.displacement[1] = 0.02;
  scales.frequency[1] = 5.0;
  StrokeOptions options;
  options.phase_step = 2 * M_PI / 10;  // One neuron spacing: the fit shifts exactly.
  const Eigen::VectorXd w = StrokeControllerParameters(dmp, scales, 1.0, options);
  const double lag = options.period / 10;
  for (double t : {0.1, 0.7, 1.3})
    EXPECT_NEAR(dmp.Value(w, t + lag)[1], dmp.Value(w, t)[0], 1e-6 * dmp.Value(w, 0.5).norm()) << t;
}

TEST(StrokeOptions, RejectsOutOfRangeFieldsByName) {
  std::string why;
  StrokeOptions options;
  options.power_fraction = 1.0;
  EXPECT_FALSE(options.IsValid(2, &why));
  EXPECT_NE(why.find("power_fraction"), std::string::npos) << why;
  options = StrokeOptions();
  options.modes = {0, 2};
  EXPECT_FALSE(options.IsValid(2, &why));
  EXPECT_NE(why.find("modes"), std::string::npos) << why;
  options.modes = {1, 1};
  EXPECT_FALSE(options.IsValid(2, &why));
  options.modes = {1};
  options.signs = {0.5};
  EXPECT_FALSE(options.IsValid(2, &why));
  EXPECT_NE(why.find("signs"), std::string::npos) << why;
  options.signs = {-1};
  EXPECT_TRUE(options.IsValid(2, &why)) << why;
  options.period = 0;
  EXPECT_FALSE(options.IsValid(2, &why));
  EXPECT_NE(why.find("period"), std::string::npos) << why;
}

}  // namespace
}  // namespace deformplan
