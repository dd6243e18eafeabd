#include "solvers/contact_force_step.h"

#include <glog/logging.h>

#include "residuals/eom_residual.h"
#include "solvers/plan_objective.h"

namespace deformplan {
namespace {

// Relative Tikhonov term on H: the force split among redundant contacts (more contacts than
// the body has DOFs) is otherwise not unique, which slows the interior-point method down.
constexpr double kRelativeRegularization = 1e-9;

}  // namespace

StatusOr<ContactForceStep> ContactForceStep::Create(const PlanProblem& plan,
                                                    const QcqpSettings& settings) {
  StatusOr<ContactForceBatch> batch = ContactForceBatch::Create(settings);
  if (!batch.ok()) return batch.status();
  return ContactForceStep(plan, std::move(batch).value());
}

std::vector<int> ContactForceStep::TouchingContacts(const Trajectory& frames, int i,
                                                   const std::vector<int>& contacts) const {
  const PlanProblem& plan = *plan_;
  std::vector<int> vertices;
  for (int c : contacts) vertices.push_back(plan.contact_candidates[c]);
  VertexEvaluation next;
  plan.model->EvaluateVertices(frames.col(i + 1), vertices, Derivatives::kNone, &next);
  std::vector<int> touching;
  for (size_t k = 0; k < contacts.size(); ++k)
    if (plan.environment->SignedDistance(next.positions.col(k)) <= plan.touch_distance)
      touching.push_back(contacts[k]);
  return touching;
}

StatusOr<QcqpProblem> ContactForceStep::BuildFrame(const Trajectory& frames,
                                                   const Eigen::VectorXd& dmp_target, int i,
                                                   const std::vector<int>& contacts) const {
  const PlanProblem& plan = *plan_;
  const ReducedModel& model = *plan.model;
  const int n = model.dof(), k = static_cast<int>(contacts.size());
  const bool first = i == 0;
  const EomResidual equations(model, plan.eom, MakeEomFrameData(plan, PlanState(), i, dmp_target),
                              first);
  Eigen::VectorXd r0(n);
  CHECK(equations.Evaluate(EquationBlocks(frames, i).data(), r0.data(), nullptr));

  std::vector<int> vertices;
  for (int c : contacts) vertices.push_back(plan.contact_candidates[c]);
  VertexEvaluation next, now;
  model.EvaluateVertices(frames.col(i + 1), vertices, Derivatives::kFirst, &next);
  model.EvaluateVertices(frames.col(i), vertices, Derivatives::kNone, &now);

  Eigen::MatrixXd b(n, 3 * k);
  Eigen::Matrix3Xd normals(3, k);
  Eigen::VectorXd penalty(3 * k);
  for (int j = 0; j < k; ++j) {
    b.middleCols(3 * j, 3) = equations.scale().asDiagonal() * next.jacobians[j].transpose();
    const std::optional<EnvironmentPoint> nearest = plan.environment->Query(next.positions.col(j));
    if (!nearest) return Status::Error("contact step: the environment is empty");
    normals.col(j) = nearest->normal;
    const Eigen::Vector3d slip = next.positions.col(j) - now.positions.col(j);
    const Eigen::Vector3d tangential = slip - nearest->normal.dot(slip) * nearest->normal;
    penalty.segment<3>(3 * j).setConstant(
        EnvCoefficient(plan) * nearest->signed_distance * nearest->signed_distance +
        ShuffleCoefficient(plan) * tangential.squaredNorm() / (plan.time_step * plan.time_step));
  }
  // H = 2 BᵀB + 2 diag(penalty) + regularization, kept as diagonal plus low rank (F = √2 Bᵀ).
  Eigen::MatrixXd factor = std::sqrt(2.0) * b.transpose();
  Eigen::VectorXd diagonal = 2.0 * penalty;
  const double largest = (diagonal + factor.rowwise().squaredNorm()).maxCoeff();
  diagonal.array() += kRelativeRegularization * largest + 1e-300;
  Eigen::VectorXd gradient = -2.0 * b.transpose() * r0;
  return QcqpProblem::Create(QcqpHessian::LowRank(std::move(diagonal), std::move(factor)),
                             std::move(gradient), std::move(normals),
                             Eigen::VectorXd::Constant(k, plan.friction));
}

ContactForceStepReport ContactForceStep::Solve(const Trajectory& frames,
                                               const Eigen::MatrixXd& dmp_targets,
                                               const std::vector<std::vector<int>>& contacts,
                                               ContactForces* forces) {
  const PlanProblem& plan = *plan_;
  ContactForceStepReport report;
  std::vector<int> frame_of_problem;
  std::vector<QcqpProblem> problems;
  std::vector<std::vector<int>> touching(plan.num_frames);
  for (int i = 0; i < plan.num_frames; ++i) {
    if (!contacts[i].empty()) touching[i] = TouchingContacts(frames, i, contacts[i]);
    if (touching[i].empty()) continue;
    StatusOr<QcqpProblem> problem = BuildFrame(frames, dmp_targets.col(i), i, touching[i]);
    if (!problem.ok()) {
      LOG(WARNING) << "frame " << i << ": " << problem.status().message();
      ++report.frames_failed;
      continue;
    }
    frame_of_problem.push_back(i);
    problems.push_back(std::move(problem).value());
  }
  const std::vector<QcqpResult> results = batch_.Solve(problems);
  report.warm_started = batch_.num_warm_started();
  for (size_t p = 0; p < results.size(); ++p) {
    const int i = frame_of_problem[p];
    report.contacts += static_cast<int>(touching[i].size());
    report.newton_steps += results[p].iterations;
    if (results[p].status != QcqpStatus::kSolved) {
      ++report.frames_failed;
      VLOG(1) << "frame " << i << ": " << results[p].BriefReport();
      continue;
    }
    ++report.frames_solved;
    (*forces)[i].setZero();
    for (size_t j = 0; j < touching[i].size(); ++j)
      (*forces)[i].col(touching[i][j]) = results[p].forces.segment<3>(3 * j);
  }
  for (int i = 0; i < plan.num_frames; ++i)
    if (touching[i].empty()) (*forces)[i].setZero();
  return report;
}

}  // namespace deformplan
