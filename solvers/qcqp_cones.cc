#include "solvers/qcqp_cones.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace deformplan {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// u_0² − |u_1|², factored so it keeps its relative accuracy near the boundary.
double SocDeterminant(const Eigen::Vector3d& u) {
  const double r = u.tail<2>().norm();
  return (u[0] - r) * (u[0] + r);
}

// The largest α ≥ 0 with u + α du in Q, for u interior: the first positive root of
// q(α) = a α² + b α + c, q the determinant along the ray (q(0) = c > 0). The ray cannot reach
// the negative branch of q > 0 (u_0 < 0) without crossing q = 0 first.
double SocMaxStep(const Eigen::Vector3d& u, const Eigen::Vector3d& du) {
  const double a = SocDeterminant(du);
  const double b = 2 * (u[0] * du[0] - u.tail<2>().dot(du.tail<2>()));
  const double c = SocDeterminant(u);
  const double scale = std::abs(b) + std::abs(a);
  if (std::abs(a) <= 1e-14 * scale) return b < 0 ? -c / b : kInfinity;
  const double discriminant = b * b - 4 * a * c;
  if (discriminant < 0) return kInfinity;  // then a > 0: q stays positive
  // Roots without cancellation: q1 = −(b + sign(b) √disc) / 2, roots q1 / a and c / q1.
  const double q1 = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  double step = kInfinity;
  for (const double root : {q1 / a, c / q1})
    if (root > 0) step = std::min(step, root);
  return step;
}

}  // namespace

ProductCone::ProductCone(int num_soc, int num_nonnegative)
    : num_soc_(num_soc), num_nonnegative_(num_nonnegative) {
  CHECK_GE(num_soc, 0);
  CHECK_GE(num_nonnegative, 0);
}

Eigen::VectorXd ProductCone::Identity() const {
  Eigen::VectorXd e = Eigen::VectorXd::Zero(dimension());
  for (int j = 0; j < num_soc_; ++j) e[3 * j] = 1;
  e.tail(num_nonnegative_).setOnes();
  return e;
}

Eigen::VectorXd ProductCone::Product(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
  Eigen::VectorXd w(dimension());
  for (int j = 0; j < num_soc_; ++j) {
    const Eigen::Vector3d a = u.segment<3>(3 * j), b = v.segment<3>(3 * j);
    w[3 * j] = a.dot(b);
    w.segment<2>(3 * j + 1) = a[0] * b.tail<2>() + b[0] * a.tail<2>();
  }
  w.tail(num_nonnegative_) = u.tail(num_nonnegative_).cwiseProduct(v.tail(num_nonnegative_));
  return w;
}

Eigen::VectorXd ProductCone::SolveProduct(const Eigen::VectorXd& lambda,
                                          const Eigen::VectorXd& v) const {
  Eigen::VectorXd x(dimension());
  for (int j = 0; j < num_soc_; ++j) {
    const Eigen::Vector3d l = lambda.segment<3>(3 * j), b = v.segment<3>(3 * j);
    // Arrow(λ) x = v: x_0 = (λ_0 v_0 − λ_1ᵀ v_1) / det λ, x_1 = (v_1 − x_0 λ_1) / λ_0.
    const double x0 = (l[0] * b[0] - l.tail<2>().dot(b.tail<2>())) / SocDeterminant(l);
    x[3 * j] = x0;
    x.segment<2>(3 * j + 1) = (b.tail<2>() - x0 * l.tail<2>()) / l[0];
  }
  x.tail(num_nonnegative_) = v.tail(num_nonnegative_).cwiseQuotient(lambda.tail(num_nonnegative_));
  return x;
}

double ProductCone::MaxStep(const Eigen::VectorXd& u, const Eigen::VectorXd& du) const {
  double step = kInfinity;
  for (int j = 0; j < num_soc_; ++j)
    step = std::min(step, SocMaxStep(u.segment<3>(3 * j), du.segment<3>(3 * j)));
  for (int i = 3 * num_soc_; i < dimension(); ++i)
    if (du[i] < 0) step = std::min(step, -u[i] / du[i]);
  return step;
}

double ProductCone::BoundaryShift(const Eigen::VectorXd& u) const {
  double shift = -kInfinity;
  for (int j = 0; j < num_soc_; ++j)
    shift = std::max(shift, u.segment<2>(3 * j + 1).norm() - u[3 * j]);
  if (num_nonnegative_ > 0) shift = std::max(shift, -u.tail(num_nonnegative_).minCoeff());
  return shift;
}

NesterovToddScaling::NesterovToddScaling(const ProductCone& cone)
    : cone_(cone),
      soc_w_(cone.num_soc()),
      soc_w_inverse_(cone.num_soc()),
      soc_w_inverse_squared_(cone.num_soc()) {}

void NesterovToddScaling::Update(const Eigen::VectorXd& s, const Eigen::VectorXd& z) {
  const int num_soc = cone_.num_soc();
  for (int j = 0; j < num_soc; ++j) {
    const Eigen::Vector3d sj = s.segment<3>(3 * j), zj = z.segment<3>(3 * j);
    const double s_det = SocDeterminant(sj), z_det = SocDeterminant(zj);
    const Eigen::Vector3d s_bar = sj / std::sqrt(s_det), z_bar = zj / std::sqrt(z_det);
    const double gamma = std::sqrt(0.5 * (1 + s_bar.dot(z_bar)));
    // w̄ = (s̄ + J z̄) / (2γ), J = diag(1, −1, −1); w̄ has unit determinant.
    Eigen::Vector3d w_bar;
    w_bar[0] = (s_bar[0] + z_bar[0]) / (2 * gamma);
    w_bar.tail<2>() = (s_bar.tail<2>() - z_bar.tail<2>()) / (2 * gamma);
    const double eta = std::pow(s_det / z_det, 0.25);
    Eigen::Matrix3d core;  // the hyperbolic rotation part, shared by W and W⁻¹ up to signs
    core(0, 0) = w_bar[0];
    core.block<2, 2>(1, 1) = Eigen::Matrix2d::Identity() +
                             w_bar.tail<2>() * w_bar.tail<2>().transpose() / (1 + w_bar[0]);
    core.block<1, 2>(0, 1) = w_bar.tail<2>().transpose();
    core.block<2, 1>(1, 0) = w_bar.tail<2>();
    soc_w_[j] = eta * core;
    core.block<1, 2>(0, 1) *= -1;
    core.block<2, 1>(1, 0) *= -1;
    soc_w_inverse_[j] = core / eta;
    soc_w_inverse_squared_[j] = soc_w_inverse_[j] * soc_w_inverse_[j];
  }
  const int m = cone_.dimension() - 3 * num_soc;
  nonnegative_w_ = (s.tail(m).array() / z.tail(m).array()).sqrt().matrix();
  nonnegative_w_inv_sq_ = z.tail(m).cwiseQuotient(s.tail(m));
  lambda_ = ApplyW(z);
}

Eigen::VectorXd NesterovToddScaling::ApplyW(const Eigen::VectorXd& v) const {
  Eigen::VectorXd out(v.size());
  for (int j = 0; j < cone_.num_soc(); ++j) out.segment<3>(3 * j) = soc_w_[j] * v.segment<3>(3 * j);
  const int m = static_cast<int>(nonnegative_w_.size());
  out.tail(m) = nonnegative_w_.cwiseProduct(v.tail(m));
  return out;
}

Eigen::VectorXd NesterovToddScaling::ApplyWInverse(const Eigen::VectorXd& v) const {
  Eigen::VectorXd out(v.size());
  for (int j = 0; j < cone_.num_soc(); ++j)
    out.segment<3>(3 * j) = soc_w_inverse_[j] * v.segment<3>(3 * j);
  const int m = static_cast<int>(nonnegative_w_.size());
  out.tail(m) = v.tail(m).cwiseQuotient(nonnegative_w_);
  return out;
}

}  // namespace deformplan
