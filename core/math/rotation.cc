#include "core/math/rotation.h"

#include <cmath>

#include <Eigen/Geometry>
#include <glog/logging.h>

namespace deformplan {
namespace {

// Rodrigues: R = I + a(s) K + b(s) K², K = [w]×, s = |w|², with
// a = sin θ / θ and b = (1 − cos θ) / θ² as functions of s = θ². Derivatives are taken in s,
// so ∂a/∂w_k = 2 a'(s) w_k has no 1/θ factor and stays smooth at w = 0.
struct RodriguesCoefficients {
  double a, da, dda;  // a, a', a''.
  double b, db, ddb;  // b, b', b''.
};

// Below s = 1 the closed forms lose digits (a'' cancels like eps/θ⁴); there the Taylor series
// a = Σ (−s)^n / (2n+1)!, b = Σ (−s)^n / (2n+2)! converge fast: 12 terms leave < 1/25!.
constexpr double kSeriesLimit = 1.0;
constexpr int kSeriesTerms = 12;

// The series' coefficients of s^n, α_n = (−1)^n / (2n+1)! in a and β_n = α_n / (2n+2) in b,
// formed once at compile time (dividing per term and call was most of the series' cost).
struct SeriesTable {
  double alpha[kSeriesTerms];
  double beta[kSeriesTerms];
};

constexpr SeriesTable MakeSeriesTable() {
  SeriesTable table{};
  double factorial = 1.0;  // (2n+1)!
  for (int n = 0; n < kSeriesTerms; ++n) {
    if (n > 0) factorial *= (2.0 * n) * (2.0 * n + 1.0);
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    table.alpha[n] = sign / factorial;
    table.beta[n] = sign / (factorial * (2.0 * n + 2.0));
  }
  return table;
}

constexpr SeriesTable kSeries = MakeSeriesTable();

RodriguesCoefficients SeriesCoefficients(double s) {
  RodriguesCoefficients k{0, 0, 0, 0, 0, 0};
  // Running powers s^n, s^(n−1), s^(n−2) (std::pow per term was a tenth of a P-step).
  double sn = 1.0, sn1 = 0.0, sn2 = 0.0;
  for (int n = 0; n < kSeriesTerms; ++n) {
    if (n > 0) {
      sn2 = sn1;
      sn1 = sn;
      sn *= s;
    }
    const double alpha = kSeries.alpha[n], beta = kSeries.beta[n];
    k.a += alpha * sn;
    k.b += beta * sn;
    if (n >= 1) {
      k.da += n * alpha * sn1;
      k.db += n * beta * sn1;
    }
    if (n >= 2) {
      k.dda += n * (n - 1) * alpha * sn2;
      k.ddb += n * (n - 1) * beta * sn2;
    }
  }
  return k;
}

RodriguesCoefficients ClosedFormCoefficients(double s) {
  const double t = std::sqrt(s);
  const double sin_t = std::sin(t), cos_t = std::cos(t);
  RodriguesCoefficients k;
  k.a = sin_t / t;
  k.b = (1.0 - cos_t) / s;
  // d/ds = (1 / 2θ) d/dθ.
  k.da = (t * cos_t - sin_t) / (2.0 * s * t);
  k.dda = -sin_t / (4.0 * s * t) - 3.0 * (t * cos_t - sin_t) / (4.0 * s * s * t);
  const double n = t * sin_t - 2.0 * (1.0 - cos_t);  // numerator of b' (times 2θ⁴)
  k.db = n / (2.0 * s * s);
  const double dn_dt = t * cos_t - sin_t;
  k.ddb = (dn_dt / (2.0 * s * s) - 2.0 * n / (s * s * t)) / (2.0 * t);
  return k;
}

RodriguesCoefficients Coefficients(double s) {
  return s < kSeriesLimit ? SeriesCoefficients(s) : ClosedFormCoefficients(s);
}

}  // namespace

Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d k;
  k << 0, -w.z(), w.y(),  //
      w.z(), 0, -w.x(),   //
      -w.y(), w.x(), 0;
  return k;
}

Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& w) {
  RotationJet jet;
  EvaluateRotation(w, 0, &jet);
  return jet.rotation;
}

void EvaluateRotation(const Eigen::Vector3d& w, int order, RotationJet* jet) {
  CHECK(order >= 0 && order <= 2) << "derivative order " << order;
  const double s = w.squaredNorm();
  const RodriguesCoefficients k = Coefficients(s);
  const Eigen::Matrix3d kw = Skew(w);
  const Eigen::Matrix3d kw2 = kw * kw;
  jet->rotation = Eigen::Matrix3d::Identity() + k.a * kw + k.b * kw2;
  if (order < 1) return;

  // E_k = ∂K/∂w_k and E_k E_l + E_l E_k = ∂²K²/∂w_k∂w_l are constants, formed once.
  static const std::array<Eigen::Matrix3d, 3> e = {
      Skew(Eigen::Vector3d::UnitX()), Skew(Eigen::Vector3d::UnitY()),
      Skew(Eigen::Vector3d::UnitZ())};
  static const std::array<std::array<Eigen::Matrix3d, 3>, 3> ee = [] {
    std::array<std::array<Eigen::Matrix3d, 3>, 3> out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[i][j] = e[i] * e[j] + e[j] * e[i];
    return out;
  }();
  std::array<Eigen::Matrix3d, 3> ek;  // E_k K + K E_k = ∂K²/∂w_k
  for (int i = 0; i < 3; ++i) {
    ek[i] = e[i] * kw + kw * e[i];
    jet->first[i] = 2.0 * w[i] * (k.da * kw + k.db * kw2) + k.a * e[i] + k.b * ek[i];
  }
  if (order < 2) return;

  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      Eigen::Matrix3d d = 4.0 * w[i] * w[j] * (k.dda * kw + k.ddb * kw2) +
                          2.0 * k.da * (w[i] * e[j] + w[j] * e[i]) +
                          2.0 * k.db * (w[i] * ek[j] + w[j] * ek[i]) +
                          k.b * ee[i][j];
      if (i == j) d += 2.0 * (k.da * kw + k.db * kw2);
      jet->second[i][j] = d;
      jet->second[j][i] = d;
    }
  }
}

Eigen::Vector3d RotationVectorFromMatrix(const Eigen::Matrix3d& rotation) {
  // Eigen goes through a quaternion, which is well conditioned also near θ = π.
  const Eigen::AngleAxisd angle_axis(rotation);
  return angle_axis.angle() * angle_axis.axis();
}

Eigen::Vector3d NearestEquivalentRotationVector(const Eigen::Vector3d& w,
                                                const Eigen::Vector3d& reference) {
  constexpr double kTwoPi = 2.0 * M_PI;
  const double theta = w.norm();
  // Near the identity the direction of w is meaningless; reference's direction is then the
  // one along which equivalents (of length 2πk) come closest.
  constexpr double kTinyAngle = 1e-12;
  if (theta < kTinyAngle) {
    const double ref_norm = reference.norm();
    if (ref_norm < kTinyAngle) return w;
    const double turns = std::round(ref_norm / kTwoPi);
    return w + turns * kTwoPi * reference / ref_norm;
  }
  const Eigen::Vector3d axis = w / theta;
  // Minimise |axis t − reference| over t = θ + 2πk: t* = axisᵀ reference.
  const double turns = std::round((axis.dot(reference) - theta) / kTwoPi);
  return axis * (theta + turns * kTwoPi);
}

void UnwrapRotationVectors(Eigen::Matrix3Xd* rotation_vectors) {
  for (Eigen::Index i = 1; i < rotation_vectors->cols(); ++i) {
    rotation_vectors->col(i) =
        NearestEquivalentRotationVector(rotation_vectors->col(i), rotation_vectors->col(i - 1));
  }
}

}  // namespace deformplan
