#include "solvers/plan_problem.h"

#include <cmath>
#include <sstream>

namespace deformplan {

std::vector<int> OutOfPlaneCoordinates(const FrameLayout& layout, const Eigen::Vector3d& normal) {
  int axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  std::vector<int> fixed = {layout.c() + axis};
  for (int k = 0; k < 3; ++k)
    if (k != axis) fixed.push_back(layout.w() + k);
  return fixed;
}

double EnvCoefficient(const PlanProblem& plan) {
  const double force_length = plan.eom.force_scale * plan.body_size;
  return plan.weights.env / (force_length * force_length);
}

double ShuffleCoefficient(const PlanProblem& plan) {
  const double force_length = plan.eom.force_scale * plan.body_size;
  return plan.weights.shuffle * plan.t_end() * plan.t_end() / (force_length * force_length);
}

bool PlanProblem::IsValid(std::string* why) const {
  std::ostringstream message;
  if (model == nullptr) {
    message << "PlanProblem.model is null";
  } else if (num_frames < 1) {
    message << "PlanProblem.num_frames = " << num_frames << " must be at least 1";
  } else if (!(time_step > 0 && std::isfinite(time_step))) {
    message << "PlanProblem.time_step = " << time_step << " must be positive";
  } else if (initial.size() != model->dof()) {
    message << "PlanProblem.initial has " << initial.size() << " entries, expected "
            << model->dof();
  } else if (!contact_candidates.empty() && environment == nullptr) {
    message << "PlanProblem has contact candidates but no environment";
  } else if (!gravity.allFinite()) {
    message << "PlanProblem.gravity = (" << gravity.transpose() << ") must be finite";
  } else if (environment != nullptr && !(friction > 0 && std::isfinite(friction))) {
    message << "PlanProblem.friction = " << friction << " must be positive with contacts";
  } else if (environment != nullptr && !(collision_margin >= 0 && std::isfinite(collision_margin))) {
    message << "PlanProblem.collision_margin = " << collision_margin << " must be non-negative";
  } else if (environment != nullptr && !(touch_distance > 0 && std::isfinite(touch_distance))) {
    message << "PlanProblem.touch_distance = " << touch_distance << " must be positive with contacts";
  } else if (!(weights.env >= 0) || !(weights.shuffle >= 0) || !(weights.collision >= 0) ||
             !(weights.self_collision >= 0)) {
    message << "PlanProblem.weights (env " << weights.env << ", shuffle " << weights.shuffle
            << ", collision " << weights.collision << ", self_collision "
            << weights.self_collision << ") must be non-negative";
  } else if (!(eom.eom > 0) || !(eom.dmp > 0)) {
    message << "PlanProblem.eom weights (" << eom.eom << ", " << eom.dmp << ") must be positive";
  } else if (eom.kinetic_vertices.empty() ||
             eom.kinetic_weights.size() != static_cast<int>(eom.kinetic_vertices.size())) {
    message << "PlanProblem.eom kinetic set is empty or its weights do not match";
  } else if (dmp.num_outputs != model->num_modes()) {
    message << "PlanProblem.dmp.num_outputs = " << dmp.num_outputs << ", expected r = "
            << model->num_modes();
  } else if (!(collision_slack >= 0)) {
    message << "PlanProblem.collision_slack = " << collision_slack << " must be non-negative";
  } else if (!(regularizers.modal_amplitude >= 0) || !(regularizers.modal_velocity >= 0)) {
    message << "PlanProblem.regularizers (" << regularizers.modal_amplitude << ", "
            << regularizers.modal_velocity << ") must be non-negative";
  } else if (surface_triangles.cols() > 0 &&
             (surface_triangles.minCoeff() < 0 ||
              surface_triangles.maxCoeff() >= model->num_vertices())) {
    message << "PlanProblem.surface_triangles has a corner outside [0, " << model->num_vertices()
            << ")";
  } else if (!(body_size > 0)) {
    message << "PlanProblem.body_size = " << body_size << " must be positive";
  } else {
    std::string dmp_why;
    if (dmp.IsValid(&dmp_why)) return true;
    message << "PlanProblem.dmp: " << dmp_why;
  }
  if (why != nullptr) *why = message.str();
  return false;
}

std::vector<Eigen::Matrix3Xd> CandidatePositions(const PlanProblem& plan,
                                                 const Trajectory& frames) {
  std::vector<Eigen::Matrix3Xd> positions(plan.num_frames);
  for (int i = 0; i < plan.num_frames; ++i) {
    VertexEvaluation eval;
    plan.model->EvaluateVertices(frames.col(i + 1), plan.contact_candidates, Derivatives::kNone,
                                 &eval);
    positions[i] = eval.positions;
  }
  return positions;
}

Status CheckTrajectoryShape(const PlanProblem& plan, const Trajectory& frames) {
  if (frames.rows() == plan.dof() && frames.cols() == plan.num_frames + 1) return Status::Ok();
  return Status::Error("initial trajectory is " + std::to_string(frames.rows()) + " x " +
                       std::to_string(frames.cols()) + ", expected " + std::to_string(plan.dof()) +
                       " x " + std::to_string(plan.num_frames + 1));
}

}  // namespace deformplan
