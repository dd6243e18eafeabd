#include "solvers/joint_plan_function.h"

#include <ceres/manifold.h>
#include <glog/logging.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "residuals/eom_residual.h"

namespace deformplan {
namespace {

// Frame i's EOM residual r_i = s ⊙ g_i (n) and the scale s, outside any problem.
Eigen::VectorXd EomResidualOf(const PlanProblem& plan, const Trajectory& frames,
                              const PlanState& state, int i, Eigen::VectorXd* scale) {
  const EomResidual equations(*plan.model, plan.eom,
                              MakeEomFrameData(plan, state, i, state.dmp_targets.col(i)), i == 0);
  Eigen::VectorXd residual(plan.dof());
  CHECK(equations.Evaluate(EquationBlocks(frames, i).data(), residual.data(), nullptr));
  *scale = equations.scale();
  return residual;
}

// ∂C/∂f_j of the contact terms of one member: 2 (λ_ENV d² + λ_SHUFFLE |Π_t Δv|²/h²) f (λ the
// unit-free EnvCoefficient and ShuffleCoefficient), the
// coefficients as PlanObjective builds them (shuffle normal at the closest point of v_next).
Eigen::Vector3d ContactTermsForceGradient(const PlanProblem& plan, const Eigen::Vector3d& next,
                                          const Eigen::Vector3d& now, const Eigen::Vector3d& f) {
  const std::optional<EnvironmentPoint> nearest = plan.environment->Query(next);
  if (!nearest) return Eigen::Vector3d::Zero();
  double coefficient = 0;
  if (plan.weights.env > 0)
    coefficient += EnvCoefficient(plan) * nearest->signed_distance * nearest->signed_distance;
  if (plan.weights.shuffle > 0) {
    const Eigen::Vector3d slip = next - now;
    const Eigen::Vector3d tangential = slip - nearest->normal.dot(slip) * nearest->normal;
    coefficient +=
        ShuffleCoefficient(plan) * tangential.squaredNorm() / (plan.time_step * plan.time_step);
  }
  return 2.0 * coefficient * f;
}

}  // namespace

JointPlanFunction::JointPlanFunction(const PlanProblem& plan, JointContacts contacts,
                                     int num_threads)
    : plan_(plan), contacts_(std::move(contacts)), num_threads_(num_threads), dmp_(plan.dmp) {
  CHECK_GE(num_threads, 1);
  CHECK_EQ(static_cast<int>(contacts_.members.size()), plan.num_frames);
  CHECK_EQ(static_cast<int>(contacts_.frames.size()), plan.num_frames);
  const int num_candidates = static_cast<int>(plan.contact_candidates.size());
  int offset = plan.num_frames * plan.dof();
  for (int i = 0; i < plan.num_frames; ++i) {
    CHECK_EQ(contacts_.members[i].size(), contacts_.frames[i].size()) << "frame " << i;
    CHECK(contacts_.members[i].empty() || plan.environment != nullptr)
        << "contacts without an environment";
    for (int c : contacts_.members[i]) CHECK(c >= 0 && c < num_candidates) << "member " << c;
    theta_offsets_.push_back(offset);
    offset += 3 * static_cast<int>(contacts_.members[i].size());
  }
  w_offset_ = offset;
  num_parameters_ = offset + dmp_.num_parameters();
}

Eigen::VectorXd JointPlanFunction::Pack(const Trajectory& frames, const ForceParameters& theta,
                                        const Eigen::VectorXd& w) const {
  const int n = plan_.dof(), t = plan_.num_frames;
  CHECK_EQ(frames.rows(), n);
  CHECK_EQ(frames.cols(), t + 1);
  CHECK_EQ(static_cast<int>(theta.size()), t);
  CHECK_EQ(w.size(), dmp_.num_parameters());
  Eigen::VectorXd x(num_parameters_);
  x.head(t * n) = frames.rightCols(t).reshaped();
  for (int i = 0; i < t; ++i) {
    CHECK_EQ(theta[i].cols(), static_cast<int>(contacts_.members[i].size())) << "frame " << i;
    x.segment(theta_offsets_[i], theta[i].size()) = theta[i].reshaped();
  }
  x.tail(w.size()) = w;
  return x;
}

Trajectory JointPlanFunction::Frames(const double* x) const {
  const int n = plan_.dof(), t = plan_.num_frames;
  Trajectory frames(n, t + 1);
  frames.col(0) = plan_.initial;
  frames.rightCols(t) = Eigen::Map<const Eigen::MatrixXd>(x, n, t);
  return frames;
}

ForceParameters JointPlanFunction::Theta(const double* x) const {
  ForceParameters theta(plan_.num_frames);
  for (int i = 0; i < plan_.num_frames; ++i)
    theta[i] =
        Eigen::Map<const Eigen::Matrix3Xd>(x + theta_offsets_[i], 3, contacts_.members[i].size());
  return theta;
}

Eigen::VectorXd JointPlanFunction::DmpParameters(const double* x) const {
  return Eigen::Map<const Eigen::VectorXd>(x + w_offset_, dmp_.num_parameters());
}

PlanState JointPlanFunction::State(const double* x) const {
  const int t = plan_.num_frames;
  const Eigen::VectorXd w = DmpParameters(x);
  PlanState state;
  state.dmp_targets.resize(plan_.model->num_modes(), t);
  for (int i = 0; i < t; ++i) state.dmp_targets.col(i) = dmp_.Value(w, i * plan_.time_step);
  state.contacts = contacts_.members;
  if (plan_.environment == nullptr || plan_.contact_candidates.empty()) return state;
  state.forces.assign(t, Eigen::Matrix3Xd::Zero(3, plan_.contact_candidates.size()));
  const ForceParameters theta = Theta(x);
  for (int i = 0; i < t; ++i)
    for (size_t k = 0; k < contacts_.members[i].size(); ++k)
      state.forces[i].col(contacts_.members[i][k]) =
          ConeForce(contacts_.frames[i][k], theta[i].col(k));
  return state;
}

std::map<PlanTerm, double> JointPlanFunction::TermCosts(const double* x) const {
  Trajectory frames = Frames(x);
  PlanObjective objective(plan_, State(x), &frames);
  return objective.TermCosts();
}

double JointPlanFunction::DmpCost(const double* x) const {
  const Trajectory frames = Frames(x);
  const PlanState state = State(x);
  const int r = plan_.model->num_modes();
  // q_i − D_i = λ_EOM/(λ_EOM + λ_DMP) (a_i − D_i), and a_i − D_i = r_i,u / s_u.
  const double share = plan_.eom.eom / (plan_.eom.eom + plan_.eom.dmp);
  double cost = 0;
  for (int i = 0; i < plan_.num_frames; ++i) {
    Eigen::VectorXd scale;
    const Eigen::VectorXd residual = EomResidualOf(plan_, frames, state, i, &scale);
    cost += (share * residual.head(r).cwiseQuotient(scale.head(r))).squaredNorm();
  }
  return cost;
}

bool JointPlanFunction::Evaluate(const double* x, double* cost, double* gradient) const {
  ++num_evaluations_;
  const int n = plan_.dof(), t = plan_.num_frames;
  Trajectory frames = Frames(x);
  const PlanState state = State(x);
  PlanObjective objective(plan_, state, &frames);
  ceres::Problem& problem = *objective.problem();
  ceres::Problem::EvaluateOptions options;
  for (int i = 1; i <= t; ++i) options.parameter_blocks.push_back(frames.col(i).data());
  options.num_threads = num_threads_;
  double half_cost = 0;
  std::vector<double> tangent_gradient;
  if (!problem.Evaluate(options, &half_cost, nullptr, gradient ? &tangent_gradient : nullptr,
                        nullptr))
    return false;
  *cost = 2.0 * half_cost;  // C = Σ|r|², Ceres reports ½ Σ r².
  if (gradient == nullptr) return true;

  // ∂C/∂P, back from each block's tangent space (planar mode: a subset manifold, whose plus
  // Jacobian puts the free coordinates in place and zeros on the fixed ones).
  int tangent_offset = 0;
  for (int i = 1; i <= t; ++i) {
    double* block = frames.col(i).data();
    Eigen::Map<Eigen::VectorXd> out(gradient + (i - 1) * n, n);
    const int size = problem.ParameterBlockTangentSize(block);
    const Eigen::Map<const Eigen::VectorXd> g(tangent_gradient.data() + tangent_offset, size);
    if (const ceres::Manifold* manifold = problem.GetManifold(block)) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus(n, size);
      CHECK(manifold->PlusJacobian(block, plus.data()));
      out = 2.0 * plus * g;
    } else {
      out = 2.0 * g;
    }
    tangent_offset += size;
  }
  std::fill(gradient + t * n, gradient + num_parameters_, 0.0);
  AddForceAndControllerGradient(frames, state, x, gradient);
  return true;
}

void JointPlanFunction::AddForceAndControllerGradient(const Trajectory& frames,
                                                      const PlanState& state, const double* x,
                                                      double* gradient) const {
  const int r = plan_.model->num_modes(), t = plan_.num_frames;
  const ForceParameters theta = Theta(x);
  Eigen::MatrixXd target_gradient(r, t);  // Column i: ∂C/∂D_i.
  tbb::task_arena arena(num_threads_);
  arena.execute([&] {
    tbb::parallel_for(0, t, [&](int i) {
      Eigen::VectorXd scale;
      const Eigen::VectorXd residual = EomResidualOf(plan_, frames, state, i, &scale);
      const Eigen::VectorXd weighted = scale.cwiseProduct(residual);  // s ⊙ r_i.
      target_gradient.col(i) = -2.0 * weighted.head(r);
      const std::vector<int>& members = contacts_.members[i];
      if (members.empty()) return;
      std::vector<int> vertices;
      for (int c : members) vertices.push_back(plan_.contact_candidates[c]);
      VertexEvaluation next, now;
      plan_.model->EvaluateVertices(frames.col(i + 1), vertices, Derivatives::kFirst, &next);
      plan_.model->EvaluateVertices(frames.col(i), vertices, Derivatives::kNone, &now);
      for (size_t k = 0; k < members.size(); ++k) {
        const Eigen::Vector3d f = state.forces[i].col(members[k]);
        const Eigen::Vector3d force_gradient =
            -2.0 * next.jacobians[k] * weighted +
            ContactTermsForceGradient(plan_, next.positions.col(k), now.positions.col(k), f);
        Eigen::Map<Eigen::Vector3d>(gradient + theta_offsets_[i] + 3 * k) =
            ConeForceGradient(contacts_.frames[i][k], theta[i].col(k), force_gradient);
      }
    });
  });
  const Eigen::VectorXd w = DmpParameters(x);
  Eigen::Map<Eigen::VectorXd> w_gradient(gradient + w_offset_, dmp_.num_parameters());
  for (int i = 0; i < t; ++i)
    dmp_.AddJacobianTransposeProduct(w, i * plan_.time_step, target_gradient.col(i), w_gradient);
}

}  // namespace deformplan
