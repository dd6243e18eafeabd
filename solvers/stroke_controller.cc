#include "solvers/stroke_controller.h"

#include <cmath>

#include <Eigen/Dense>
#include <glog/logging.h>

namespace deformplan {
namespace {

// Samples of the period the least-squares fit of β uses: many per neuron, so that the fit is
// of the whole wave and not of its values at the neurons' centres.
constexpr int kSamplesPerPeriod = 400;

}  // namespace

bool StrokeOptions::IsValid(int num_modes, std::string* why) const {
  auto fail = [why](const std::string& field, double value, const std::string& range) {
    *why = "StrokeOptions." + field + " = " + std::to_string(value) + " must be " + range;
    return false;
  };
  if (!(period > 0) || !std::isfinite(period)) return fail("period", period, "finite and > 0");
  if (!(power_fraction > 0 && power_fraction < 1))
    return fail("power_fraction", power_fraction, "in (0, 1)");
  if (!(amplitude >= 0) || !std::isfinite(amplitude))
    return fail("amplitude", amplitude, "finite and >= 0");
  if (!std::isfinite(phase_step)) return fail("phase_step", phase_step, "finite");
  if (!(alpha > 0) || !std::isfinite(alpha)) return fail("alpha", alpha, "finite and > 0");
  std::vector<bool> seen(num_modes, false);
  for (int k : modes) {
    if (k < 0 || k >= num_modes)
      return fail("modes[]", k, "in [0, " + std::to_string(num_modes) + ")");
    if (seen[k]) return fail("modes[]", k, "listed once");
    seen[k] = true;
  }
  if (!signs.empty() && signs.size() != modes.size())
    return fail("signs.size()", signs.size(), "0 or modes.size() = " + std::to_string(modes.size()));
  for (double s : signs)
    if (s != 1 && s != -1) return fail("signs[]", s, "+1 or -1");
  return true;
}

double StrokeProfile(double phase, double power_fraction) {
  const double x = phase / (2 * M_PI) - std::floor(phase / (2 * M_PI));  // In [0, 1).
  if (x < power_fraction) return -1 + 2 * x / power_fraction;
  return 1 - 2 * (x - power_fraction) / (1 - power_fraction);
}

Eigen::VectorXd StrokeControllerParameters(const Dmp& dmp, const ModalScales& scales,
                                           double body_size, const StrokeOptions& options) {
  CHECK(dmp.periodic());
  const int r = dmp.num_outputs();
  const int n = dmp.num_neurons();
  CHECK_EQ(scales.stiffness.size(), r);
  std::string why;
  CHECK(options.IsValid(r, &why)) << why;
  std::vector<int> modes = options.modes;
  if (modes.empty())
    for (int k = 0; k < r; ++k) modes.push_back(k);

  Eigen::VectorXd w = Eigen::VectorXd::Zero(dmp.num_parameters());
  for (int i = 0; i < n; ++i) {
    w[dmp.log_alpha_index(i)] = std::log(options.alpha);
    w[dmp.mu_index(i)] = 2 * M_PI * i / n;
  }
  dmp.SetTau(options.period, &w);

  // Φ (samples × N) and the wanted deformations U (samples × r); the smooth fit is Φ Φ⁺ U.
  Eigen::MatrixXd basis(kSamplesPerPeriod, n);
  Eigen::MatrixXd wanted = Eigen::MatrixXd::Zero(kSamplesPerPeriod, r);
  DmpBasis evaluation;
  for (int s = 0; s < kSamplesPerPeriod; ++s) {
    const double t = options.period * s / kSamplesPerPeriod;
    dmp.EvaluateBasis(w, t, &evaluation);
    basis.row(s) = evaluation.phi.transpose();
    const double phase = 2 * M_PI * t / options.period;
    for (size_t i = 0; i < modes.size(); ++i) {
      const int k = modes[i];
      const double sign = options.signs.empty() ? 1.0 : options.signs[i];
      const double modal_amplitude = options.amplitude * body_size / scales.displacement[k];
      wanted(s, k) = sign * modal_amplitude *
                     StrokeProfile(phase - i * options.phase_step, options.power_fraction);
    }
  }
  const auto solver = basis.colPivHouseholderQr();
  const Eigen::MatrixXd smooth = basis * solver.solve(wanted);
  // q = K u + M ü per mode; ü by periodic central differences over the sample spacing.
  const double dt = options.period / kSamplesPerPeriod;
  Eigen::MatrixXd controls = smooth * scales.stiffness.asDiagonal();
  if (options.inertial) {
    const Eigen::VectorXd modal_mass =
        scales.stiffness.cwiseQuotient(scales.frequency.cwiseAbs2());
    for (int s = 0; s < kSamplesPerPeriod; ++s) {
      const int before = (s + kSamplesPerPeriod - 1) % kSamplesPerPeriod;
      const int after = (s + 1) % kSamplesPerPeriod;
      const Eigen::RowVectorXd acceleration =
          (smooth.row(after) - 2 * smooth.row(s) + smooth.row(before)) / (dt * dt);
      controls.row(s) += acceleration.cwiseProduct(modal_mass.transpose());
    }
  }
  const Eigen::MatrixXd beta = solver.solve(controls);  // N × r.
  for (int i = 0; i < n; ++i) w.segment(dmp.beta_index(i), r) = beta.row(i).transpose();
  return w;
}

}  // namespace deformplan
