// Shared derivative checks by central differences: a generic one for any vector function with
// an analytic Jacobian (reusable for residuals), and the full set for a ReducedModel (v_j, ∂v_j,
// ∂²v_j, P, ∇P, ∇²P) at a given configuration.
//
// Guard against checking a derivative against itself: the numeric side only ever calls the
// next-lower-order analytic quantity (positions for ∂v, ∂v for ∂²v, P for ∇P, ∇P for ∇²P), and
// a result that matches its central difference bit for bit is reported as a failure, because
// round-off makes genuinely independent paths disagree in the last digits.
#ifndef DEFORMPLAN_TEST_TESTING_REDUCED_MODEL_CHECKER_H_
#define DEFORMPLAN_TEST_TESTING_REDUCED_MODEL_CHECKER_H_

#include <algorithm>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "core/model/reduced_model.h"

namespace deformplan {
namespace testing {

struct DerivativeCheckOptions {
  double step = 1e-5;                 // Central-difference step in every coordinate.
  double relative_tolerance = 1e-6;   // Allowed max-entry error relative to the matrix scale.
  double absolute_tolerance = 1e-9;   // Floor of that scale, so exact zeros compare absolutely.
};

// Checks `analytic` (m × n) against the central differences of f: R^n → R^m at x. `what` names
// the quantity in the failure message.
inline ::testing::AssertionResult CheckJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f,
    const Eigen::MatrixXd& analytic, const Eigen::VectorXd& x,
    const DerivativeCheckOptions& options, const std::string& what) {
  const Eigen::Index n = x.size();
  const Eigen::VectorXd f0 = f(x);
  if (analytic.rows() != f0.size() || analytic.cols() != n) {
    return ::testing::AssertionFailure()
           << what << ": analytic is " << analytic.rows() << " × " << analytic.cols()
           << ", expected " << f0.size() << " × " << n;
  }
  Eigen::MatrixXd numeric(f0.size(), n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += options.step;
    xm[k] -= options.step;
    numeric.col(k) = (f(xp) - f(xm)) / (2.0 * options.step);
  }
  const double scale =
      std::max({options.absolute_tolerance / options.relative_tolerance,
                analytic.cwiseAbs().maxCoeff(), numeric.cwiseAbs().maxCoeff()});
  Eigen::Index row = 0, col = 0;
  const double error = (analytic - numeric).cwiseAbs().maxCoeff(&row, &col);
  if (error > options.relative_tolerance * scale) {
    return ::testing::AssertionFailure()
           << what << ": entry (" << row << ", " << col << ") analytic " << analytic(row, col)
           << " vs central difference " << numeric(row, col) << " (error " << error
           << ", scale " << scale << ")";
  }
  if (numeric.cwiseAbs().maxCoeff() > 0 && (analytic.array() == numeric.array()).all()) {
    return ::testing::AssertionFailure()
           << what << ": analytic equals its central difference bit for bit; the analytic "
                      "path is probably a finite difference itself";
  }
  return ::testing::AssertionSuccess();
}

// A random configuration p = (u, c, w) with entries uniform in ±u_scale, ±c_scale, ±w_scale.
inline Eigen::VectorXd RandomConfiguration(const ReducedModel& model, unsigned seed,
                                           double u_scale, double c_scale = 1.0,
                                           double w_scale = 2.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const FrameLayout layout = model.layout();
  Eigen::VectorXd p(layout.dof());
  for (int k = 0; k < layout.dof(); ++k) {
    const double scale = k < layout.c() ? u_scale : (k < layout.w() ? c_scale : w_scale);
    p[k] = scale * unit(rng);
  }
  return p;
}

namespace internal {

// a and b agree up to round-off of their magnitude.
inline bool SameUpToRoundoff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  if (a.size() == 0) return true;
  return (a - b).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, a.cwiseAbs().maxCoeff());
}

// The positions of an evaluation stacked vertex by vertex (3K).
inline Eigen::VectorXd StackPositions(const VertexEvaluation& e) {
  return Eigen::Map<const Eigen::VectorXd>(e.positions.data(), e.positions.size());
}

}  // namespace internal

// Checks ∂v_j/∂p against central differences of v_j, and ∂²v_j/∂p² against central
// differences of ∂v_j/∂p, for every j in `vertices`; also that the three derivative levels
// report the same lower-order values.
inline ::testing::AssertionResult CheckVertexDerivatives(const ReducedModel& model,
                                                         const Eigen::VectorXd& p,
                                                         const std::vector<int>& vertices,
                                                         const DerivativeCheckOptions& options) {
  const int n = model.dof();
  const int k = static_cast<int>(vertices.size());
  VertexEvaluation none, first, second;
  model.EvaluateVertices(p, vertices, Derivatives::kNone, &none);
  model.EvaluateVertices(p, vertices, Derivatives::kFirst, &first);
  model.EvaluateVertices(p, vertices, Derivatives::kFirstAndSecond, &second);
  if (none.positions.cols() != k || first.jacobians.size() != vertices.size() ||
      second.hessians.size() != vertices.size()) {
    return ::testing::AssertionFailure() << "evaluation has the wrong number of vertices";
  }
  if (!internal::SameUpToRoundoff(none.positions, first.positions) ||
      !internal::SameUpToRoundoff(none.positions, second.positions)) {
    return ::testing::AssertionFailure() << "positions differ between derivative levels";
  }

  Eigen::MatrixXd jacobian(3 * k, n);  // rows 3a..3a+2: vertex a
  Eigen::MatrixXd hessian(3 * k * n, n);  // rows (3a + i) n ..: ∂²(v_a)_i/∂p²
  for (int a = 0; a < k; ++a) {
    if (!internal::SameUpToRoundoff(first.jacobians[a], second.jacobians[a])) {
      return ::testing::AssertionFailure() << "Jacobians differ between derivative levels";
    }
    jacobian.middleRows(3 * a, 3) = first.jacobians[a];
    hessian.middleRows(3 * a * n, 3 * n) = second.hessians[a];
  }
  const auto positions = [&](const Eigen::VectorXd& q) {
    VertexEvaluation e;
    model.EvaluateVertices(q, vertices, Derivatives::kNone, &e);
    return Eigen::VectorXd(internal::StackPositions(e));
  };
  ::testing::AssertionResult result =
      CheckJacobian(positions, jacobian, p, options, "vertex Jacobian ∂v/∂p");
  if (!result) return result;

  // Hessian row (3a + i) n + l, column m is ∂²(v_a)_i/∂p_l∂p_m = ∂/∂p_m of Jacobian entry
  // (3a + i, l); the stacked Jacobian is column-major per vertex: index l·3 + i within a.
  const auto jacobians = [&](const Eigen::VectorXd& q) {
    VertexEvaluation e;
    model.EvaluateVertices(q, vertices, Derivatives::kFirst, &e);
    Eigen::VectorXd out(3 * k * n);
    for (int a = 0; a < k; ++a)
      for (int i = 0; i < 3; ++i)
        for (int l = 0; l < n; ++l) out[(3 * a + i) * n + l] = e.jacobians[a](i, l);
    return out;
  };
  return CheckJacobian(jacobians, hessian, p, options, "vertex Hessian ∂²v/∂p²");
}

// Checks ∇P against central differences of P and ∇²P against central differences of ∇P.
inline ::testing::AssertionResult CheckPotentialDerivatives(const ReducedModel& model,
                                                            const Eigen::VectorXd& p,
                                                            const DerivativeCheckOptions& options) {
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  const double value = model.Potential(p, &gradient, &hessian);
  if (value != model.Potential(p, nullptr, nullptr)) {
    return ::testing::AssertionFailure() << "P differs with and without derivatives";
  }
  const auto energy = [&](const Eigen::VectorXd& q) {
    return Eigen::VectorXd::Constant(1, model.Potential(q, nullptr, nullptr)).eval();
  };
  ::testing::AssertionResult result =
      CheckJacobian(energy, gradient.transpose(), p, options, "potential gradient ∇P");
  if (!result) return result;
  const auto gradients = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd g;
    model.Potential(q, &g, nullptr);
    return g;
  };
  return CheckJacobian(gradients, hessian, p, options, "potential Hessian ∇²P");
}

// All checks of a reduced model at p.
inline ::testing::AssertionResult CheckReducedModelDerivatives(
    const ReducedModel& model, const Eigen::VectorXd& p, const std::vector<int>& vertices,
    const DerivativeCheckOptions& options = DerivativeCheckOptions()) {
  ::testing::AssertionResult result = CheckVertexDerivatives(model, p, vertices, options);
  if (!result) return result;
  return CheckPotentialDerivatives(model, p, options);
}

}  // namespace testing
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_REDUCED_MODEL_CHECKER_H_
