#include "core/control/dmp.h"

#include <cmath>
#include <random>
#include <sstream>

#include <glog/logging.h>

namespace deformplan {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

bool Fail(const std::string& message, std::string* why) {
  if (why != nullptr) *why = message;
  return false;
}

}  // namespace

bool DmpShape::IsValid(std::string* why) const {
  std::ostringstream s;
  if (num_neurons < 1) {
    s << "DmpShape.num_neurons = " << num_neurons << " must be >= 1";
  } else if (num_outputs < 1) {
    s << "DmpShape.num_outputs = " << num_outputs << " must be >= 1";
  } else if (kind == DmpKind::kNonPeriodic && !(t_end > 0.0)) {
    s << "DmpShape.t_end = " << t_end << " must be > 0 for a non-periodic DMP";
  } else {
    return true;
  }
  return Fail(s.str(), why);
}

bool DmpInitOptions::IsValid(std::string* why) const {
  std::ostringstream s;
  if (!(tau > 0.0) || !std::isfinite(tau)) {
    s << "DmpInitOptions.tau = " << tau << " must be finite and > 0";
  } else if (!(alpha > 0.0) || !std::isfinite(alpha)) {
    s << "DmpInitOptions.alpha = " << alpha << " must be finite and > 0";
  } else if (!(alpha_spread >= 0.0) || !std::isfinite(alpha_spread)) {
    s << "DmpInitOptions.alpha_spread = " << alpha_spread << " must be finite and >= 0";
  } else if (!(beta_scale >= 0.0) || !std::isfinite(beta_scale)) {
    s << "DmpInitOptions.beta_scale = " << beta_scale << " must be finite and >= 0";
  } else {
    return true;
  }
  return Fail(s.str(), why);
}

Dmp::Dmp(const DmpShape& shape) : shape_(shape) {
  std::string why;
  CHECK(shape_.IsValid(&why)) << why;
}

int Dmp::num_parameters() const {
  return num_neurons() * (num_outputs() + 2) + (periodic() ? 1 : 0);
}

int Dmp::log_tau_index() const {
  CHECK(periodic()) << "a non-periodic DMP has no period";
  return num_neurons() * (num_outputs() + 2);
}

double Dmp::Tau(const Eigen::Ref<const Eigen::VectorXd>& w) const {
  CheckSize(w);
  return std::exp(w[log_tau_index()]);
}

void Dmp::SetTau(double tau, Eigen::VectorXd* w) const {
  CHECK_GT(tau, 0.0);
  CheckSize(*w);
  (*w)[log_tau_index()] = std::log(tau);
}

Eigen::VectorXd Dmp::InitialParameters(const DmpInitOptions& options) const {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n_count = num_neurons();
  Eigen::VectorXd w(num_parameters());
  for (int n = 0; n < n_count; ++n) {
    w[log_alpha_index(n)] = std::log(options.alpha) + options.alpha_spread * unit(rng);
    w[mu_index(n)] = periodic() ? kTwoPi * n / n_count : (n + 0.5) / n_count;
    for (int k = 0; k < num_outputs(); ++k) w[beta_index(n) + k] = options.beta_scale * unit(rng);
  }
  if (periodic()) w[log_tau_index()] = std::log(options.tau);
  return w;
}

void Dmp::EvaluateBasis(const Eigen::Ref<const Eigen::VectorXd>& w, double t,
                        DmpBasis* basis) const {
  CheckSize(w);
  const int n_count = num_neurons();
  basis->phi.resize(n_count);
  basis->dphi_dlog_alpha.resize(n_count);
  basis->dphi_dmu.resize(n_count);
  basis->dphi_dlog_tau.setZero(n_count);
  basis->dphi_dt.resize(n_count);
  if (periodic()) {
    const double omega = kTwoPi / std::exp(w[log_tau_index()]);  // 2π/τ
    for (int n = 0; n < n_count; ++n) {
      const double alpha = std::exp(w[log_alpha_index(n)]);
      const double theta = omega * t - w[mu_index(n)];
      const double phi = std::exp(alpha * (std::cos(theta) - 1.0));
      // ∂φ/∂θ = −α sin θ φ; θ depends on μ (−1), t (ω) and s = log τ (−ω t).
      const double dphi_dtheta = -alpha * std::sin(theta) * phi;
      basis->phi[n] = phi;
      basis->dphi_dlog_alpha[n] = alpha * (std::cos(theta) - 1.0) * phi;
      basis->dphi_dmu[n] = -dphi_dtheta;
      basis->dphi_dlog_tau[n] = -omega * t * dphi_dtheta;
      basis->dphi_dt[n] = omega * dphi_dtheta;
    }
  } else {
    const double inv_t_end = 1.0 / shape_.t_end;
    for (int n = 0; n < n_count; ++n) {
      const double alpha = std::exp(w[log_alpha_index(n)]);
      const double x = t * inv_t_end - w[mu_index(n)];
      const double phi = std::exp(-alpha * x * x);
      const double dphi_dx = -2.0 * alpha * x * phi;
      basis->phi[n] = phi;
      basis->dphi_dlog_alpha[n] = -alpha * x * x * phi;
      basis->dphi_dmu[n] = -dphi_dx;
      basis->dphi_dt[n] = inv_t_end * dphi_dx;
    }
  }
}

Eigen::VectorXd Dmp::Value(const Eigen::Ref<const Eigen::VectorXd>& w, double t) const {
  DmpBasis basis;
  EvaluateBasis(w, t, &basis);
  return ValueFromBasis(w, basis);
}

Eigen::VectorXd Dmp::ValueFromBasis(const Eigen::Ref<const Eigen::VectorXd>& w,
                                    const DmpBasis& basis) const {
  CheckSize(w);
  CHECK_EQ(basis.phi.size(), num_neurons());
  return Beta(w) * basis.phi;
}

Eigen::MatrixXd Dmp::Jacobian(const Eigen::Ref<const Eigen::VectorXd>& w, double t) const {
  DmpBasis basis;
  EvaluateBasis(w, t, &basis);
  const auto beta = Beta(w);
  const int r = num_outputs();
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(r, num_parameters());
  for (int n = 0; n < num_neurons(); ++n) {
    jacobian.col(log_alpha_index(n)) = beta.col(n) * basis.dphi_dlog_alpha[n];
    jacobian.col(mu_index(n)) = beta.col(n) * basis.dphi_dmu[n];
    jacobian.block(0, beta_index(n), r, r).diagonal().setConstant(basis.phi[n]);
  }
  if (periodic()) jacobian.col(log_tau_index()) = beta * basis.dphi_dlog_tau;
  return jacobian;
}

Eigen::VectorXd Dmp::TimeDerivative(const Eigen::Ref<const Eigen::VectorXd>& w, double t) const {
  DmpBasis basis;
  EvaluateBasis(w, t, &basis);
  return Beta(w) * basis.dphi_dt;
}

void Dmp::AddJacobianTransposeProduct(const Eigen::Ref<const Eigen::VectorXd>& w, double t,
                                      const Eigen::Ref<const Eigen::VectorXd>& v,
                                      Eigen::Ref<Eigen::VectorXd> gradient) const {
  DmpBasis basis;
  EvaluateBasis(w, t, &basis);
  AddJacobianTransposeProduct(w, basis, v, gradient);
}

void Dmp::AddJacobianTransposeProduct(const Eigen::Ref<const Eigen::VectorXd>& w,
                                      const DmpBasis& basis,
                                      const Eigen::Ref<const Eigen::VectorXd>& v,
                                      Eigen::Ref<Eigen::VectorXd> gradient) const {
  CheckSize(w);
  CHECK_EQ(basis.phi.size(), num_neurons());
  CHECK_EQ(v.size(), num_outputs());
  CHECK_EQ(gradient.size(), num_parameters());
  const int n_count = num_neurons();
  // vᵀ ∂D/∂(neuron-n scalar) = (β_nᵀ v) ∂φ_n/∂(scalar), so one projection serves α, μ and τ.
  const Eigen::VectorXd projected = Beta(w).transpose() * v;  // N
  gradient.segment(log_alpha_index(0), n_count) += projected.cwiseProduct(basis.dphi_dlog_alpha);
  gradient.segment(mu_index(0), n_count) += projected.cwiseProduct(basis.dphi_dmu);
  Eigen::Map<Eigen::MatrixXd>(gradient.data() + beta_index(0), num_outputs(), n_count) +=
      v * basis.phi.transpose();
  if (periodic()) gradient[log_tau_index()] += projected.dot(basis.dphi_dlog_tau);
}

Eigen::Map<const Eigen::MatrixXd> Dmp::Beta(const Eigen::Ref<const Eigen::VectorXd>& w) const {
  return Eigen::Map<const Eigen::MatrixXd>(w.data() + beta_index(0), num_outputs(), num_neurons());
}

void Dmp::CheckSize(const Eigen::Ref<const Eigen::VectorXd>& w) const {
  CHECK_EQ(w.size(), num_parameters()) << "DMP parameter vector has the wrong size";
}

}  // namespace deformplan
