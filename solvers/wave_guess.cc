#include "solvers/wave_guess.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <glog/logging.h>

#include "residuals/eom_residual.h"
#include "solvers/initial_guess.h"

namespace deformplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<int> AllVertices(const ReducedModel& model) {
  std::vector<int> all(model.num_vertices());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

// e(t): 0 at t = 0, 1 from t_r on, C¹ (cubic smoothstep).
double Ramp(double t, double ramp_time) {
  const double x = std::clamp(t / ramp_time, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// The deformation coordinates u (r) whose displacement best matches `displacement` (3 × V) at
// p_0 in the mass norm: (Σ_k m_k J_kᵀ J_k) u = Σ_k m_k J_kᵀ d_k, J_k = ∂v_k/∂u (3 × r).
class ModalProjection {
 public:
  explicit ModalProjection(const PlanProblem& plan) : model_(*plan.model) {
    model_.EvaluateVertices(plan.initial, AllVertices(model_), Derivatives::kFirst, &rest_);
    const int r = model_.num_modes();
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(r, r);
    for (int k = 0; k < model_.num_vertices(); ++k) {
      const auto j = rest_.jacobians[k].leftCols(r);
      gram.noalias() += model_.vertex_masses()(k) * j.transpose() * j;
    }
    gram_.compute(gram);
    CHECK_EQ(gram_.info(), Eigen::Success) << "deformation Jacobians at p_0 are rank deficient";
  }

  Eigen::VectorXd Project(const Eigen::Matrix3Xd& displacement) const {
    const int r = model_.num_modes();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(r);
    for (int k = 0; k < model_.num_vertices(); ++k)
      rhs.noalias() += model_.vertex_masses()(k) * rest_.jacobians[k].leftCols(r).transpose() *
                       displacement.col(k);
    return gram_.solve(rhs);
  }

  const Eigen::Matrix3Xd& rest_positions() const { return rest_.positions; }

 private:
  const ReducedModel& model_;
  VertexEvaluation rest_;  // At p_0, first derivatives.
  Eigen::LDLT<Eigen::MatrixXd> gram_;
};

// Solves frame i's equations of motion in the free rigid coordinates of `next` (n; its u block
// is given): the rows of g for `coordinates` (indices into p; row k of g is the force
// conjugate to p_k) over the same coordinates, Gauss–Newton with step halving. Returns the
// remaining |g|∞ over those rows (N, or N m for rotations).
double SolveRigidFrame(const EomResidual& eom, const std::vector<int>& coordinates,
                       const Eigen::VectorXd& now, const Eigen::VectorXd& before,
                       int max_iterations, double tolerance, Eigen::VectorXd* next) {
  const int n = static_cast<int>(next->size());
  const int m = static_cast<int>(coordinates.size());
  const double* blocks[3] = {next->data(), now.data(), before.data()};
  Eigen::VectorXd residual(n);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(n, n);
  double* jacobians[3] = {jacobian.data(), nullptr, nullptr};
  // g = residual / scale: the residual is S g / F_ref.
  const auto force = [&](bool with_jacobian) {
    CHECK(eom.Evaluate(blocks, residual.data(), with_jacobian ? jacobians : nullptr));
    Eigen::VectorXd g(m);
    for (int a = 0; a < m; ++a) g(a) = residual(coordinates[a]) / eom.scale()(coordinates[a]);
    return g;
  };
  Eigen::VectorXd g = force(true);
  for (int iteration = 0; iteration < max_iterations && g.lpNorm<Eigen::Infinity>() > tolerance;
       ++iteration) {
    Eigen::MatrixXd dg(m, m);  // ∂g/∂p over the free coordinates.
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        dg(a, b) = jacobian(coordinates[a], coordinates[b]) / eom.scale()(coordinates[a]);
    const Eigen::VectorXd step = dg.colPivHouseholderQr().solve(-g);
    const Eigen::VectorXd start = *next;
    const double start_norm = g.norm();
    // Halve the step until |g| decreases (the drag makes g non-linear in p_{i+1}).
    for (double fraction = 1.0; fraction > 1e-6; fraction *= 0.5) {
      for (int a = 0; a < m; ++a)
        (*next)(coordinates[a]) = start(coordinates[a]) + fraction * step(a);
      if (force(false).norm() < start_norm) break;
    }
    g = force(true);
  }
  return g.lpNorm<Eigen::Infinity>();
}

}  // namespace

bool WaveGuessOptions::IsValid(std::string* why) const {
  std::ostringstream message;
  if (!(frequency > 0)) {
    message << "WaveGuessOptions.frequency = " << frequency << " must be positive";
  } else if (!(amplitude > 0)) {
    message << "WaveGuessOptions.amplitude = " << amplitude << " must be positive";
  } else if (!(wavelength > 0)) {
    message << "WaveGuessOptions.wavelength = " << wavelength << " must be positive";
  } else if (!(ramp_time > 0)) {
    message << "WaveGuessOptions.ramp_time = " << ramp_time << " must be positive";
  } else if (max_newton_iterations < 1) {
    message << "WaveGuessOptions.max_newton_iterations = " << max_newton_iterations
            << " must be at least 1";
  } else if (!(residual_tolerance > 0 && residual_tolerance < 1)) {
    message << "WaveGuessOptions.residual_tolerance = " << residual_tolerance
            << " must be in (0, 1)";
  } else {
    return true;
  }
  *why = message.str();
  return false;
}

SwimmingFrame ComputeSwimmingFrame(const PlanProblem& plan, const Eigen::Vector3d& target) {
  VertexEvaluation rest;
  plan.model->EvaluateVertices(plan.initial, AllVertices(*plan.model), Derivatives::kNone, &rest);
  // Unweighted: lumped masses of a structured tet split are skewed along the split's diagonal
  // (by 11° on a 10 × 2 × 2-cube box), while the vertex grid keeps the shape's symmetry.
  const Eigen::Vector3d centre = rest.positions.rowwise().mean();
  const Eigen::Matrix3Xd offsets = rest.positions.colwise() - centre;
  const Eigen::Matrix3d covariance = offsets * offsets.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(covariance);  // Ascending.
  SwimmingFrame frame;
  frame.axis = principal.eigenvectors().col(2);
  const Eigen::Vector3d toward = target - plan.initial.segment<3>(plan.model->layout().c());
  if (frame.axis.dot(toward) < 0) frame.axis = -frame.axis;
  if (plan.planar_normal) {
    frame.lateral = plan.planar_normal->cross(frame.axis).normalized();
  } else {
    frame.lateral = principal.eigenvectors().col(0);
  }
  const Eigen::RowVectorXd along = frame.axis.transpose() * offsets;
  frame.length = along.maxCoeff() - along.minCoeff();
  return frame;
}

StatusOr<Trajectory> WaveGuess(const PlanProblem& plan, const WaveGuessOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  if (plan.external_force == nullptr)
    return Status::Error("a wave guess needs a fluid (the plan has no external drag force)");
  const FrameLayout layout = plan.model->layout();
  const Eigen::Vector3d c_0 = plan.initial.segment<3>(layout.c());
  const SwimmingFrame frame =
      ComputeSwimmingFrame(plan, plan.task.com_target ? plan.task.com_target->point : c_0);

  // d(t) = A L e(t) (sin ωt · s cos φ − cos ωt · s sin φ) · lateral, φ = 2π s / λ: two fixed
  // patterns, so u(t) is the same combination of their two projections.
  const ModalProjection projection(plan);
  const Eigen::Matrix3Xd& rest = projection.rest_positions();
  const Eigen::RowVectorXd along = frame.axis.transpose() * (rest.colwise() - c_0);
  Eigen::Matrix3Xd cosine_pattern(3, rest.cols()), sine_pattern(3, rest.cols());
  for (int k = 0; k < rest.cols(); ++k) {
    const double s = (along.maxCoeff() - along(k)) / frame.length;  // 0 at the head.
    const double phase = 2 * kPi * s / options.wavelength;
    cosine_pattern.col(k) = s * std::cos(phase) * frame.lateral;
    sine_pattern.col(k) = s * std::sin(phase) * frame.lateral;
  }
  const double scale = options.amplitude * frame.length;
  const Eigen::VectorXd u_cosine = scale * projection.Project(cosine_pattern);
  const Eigen::VectorXd u_sine = scale * projection.Project(sine_pattern);

  std::vector<int> free_coordinates;
  const std::vector<int> fixed =
      plan.planar_normal ? OutOfPlaneCoordinates(layout, *plan.planar_normal) : std::vector<int>{};
  for (int a = layout.c(); a < layout.dof(); ++a)
    if (std::find(fixed.begin(), fixed.end(), a) == fixed.end()) free_coordinates.push_back(a);

  Trajectory frames = StaticGuess(plan);
  const double omega = 2 * kPi * options.frequency;
  const double tolerance = options.residual_tolerance * plan.eom.force_scale;
  EomFrameData data;
  data.time_step = plan.time_step;
  data.dmp_target = Eigen::VectorXd::Zero(layout.r);
  data.external_force = plan.external_force;
  for (int i = 0; i < plan.num_frames; ++i) {
    const double t = (i + 1) * plan.time_step;
    const Eigen::VectorXd before = frames.col(std::max(i - 1, 0));
    Eigen::VectorXd next = 2 * frames.col(i) - before;  // Constant velocity.
    next.head(layout.r) = Ramp(t, options.ramp_time) *
                          (std::sin(omega * t) * u_cosine - std::cos(omega * t) * u_sine);
    const EomResidual eom(*plan.model, plan.eom, data, /*first_frame=*/i == 0);
    const double residual =
        SolveRigidFrame(eom, free_coordinates, frames.col(i), before,
                        options.max_newton_iterations, tolerance, &next);
    if (!(residual <= tolerance)) {
      std::ostringstream message;
      message << "wave guess: the rigid motion of frame " << i + 1 << " did not converge "
              << "(rigid EOM residual " << residual << " > " << tolerance << " after "
              << options.max_newton_iterations << " Gauss-Newton iterations)";
      return Status::Error(message.str());
    }
    frames.col(i + 1) = next;
  }
  return frames;
}

}  // namespace deformplan
