#include "solvers/plan_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glog/logging.h>

#include "core/math/rotation.h"
#include "solvers/obstacle_clearance.h"
#include "solvers/rotation_swept.h"

namespace deformplan {
namespace {

Eigen::Vector3d Up(const PlanProblem& plan) {
  return plan.gravity.norm() > 0 ? Eigen::Vector3d(-plan.gravity.normalized())
                                 : Eigen::Vector3d::UnitZ();
}
Eigen::Vector3d Com(const PlanProblem& plan, const Trajectory& frames, int i) {
  return frames.col(i).segment<3>(plan.model->layout().c());
}
Eigen::Vector3d RotationVector(const PlanProblem& plan, const Trajectory& frames, int i) {
  return frames.col(i).segment<3>(plan.model->layout().w());
}

}  // namespace

std::map<std::string, TaskError> TaskErrors(const PlanProblem& plan, const Trajectory& frames) {
  std::map<std::string, TaskError> errors;
  const TaskSettings& task = plan.task;
  const double h = plan.time_step;
  if (task.com_target)
    errors["com_target"] = {(Com(plan, frames, task.com_target->frame) - task.com_target->point).norm(), "m"};
  if (task.height)
    errors["height"] = {std::abs(Up(plan).dot(Com(plan, frames, task.height->frame)) - task.height->height), "m"};
  if (task.clearance && plan.environment != nullptr) {
    // How far the closest candidate falls short of the clearance in the worst frame (0 when
    // airborne throughout).
    double worst = 0;
    for (int i = task.clearance->frames.first; i <= task.clearance->frames.last; ++i)
      worst = std::max(worst, task.clearance->clearance - WorldClearance(plan, frames.col(i)));
    errors["clearance"] = {worst, "m"};
  }
  if (task.com_velocity) {
    double sum = 0;
    const FrameRange& range = task.com_velocity->frames;
    for (int i = range.first; i <= range.last; ++i)
      sum += ((Com(plan, frames, i) - Com(plan, frames, i - 1)) / h - task.com_velocity->velocity).squaredNorm();
    errors["com_velocity"] = {std::sqrt(sum / (range.last - range.first + 1)), "m/s"};
  }
  if (task.orientation) {
    double worst = 0;
    const Eigen::Matrix3d target = RotationFromVector(task.orientation->target);
    for (int i = task.orientation->frames.first; i <= task.orientation->frames.last; ++i) {
      const Eigen::Matrix3d relative = RotationFromVector(RotationVector(plan, frames, i)) * target.transpose();
      worst = std::max(worst, RotationVectorFromMatrix(relative).norm());
    }
    errors["orientation"] = {worst, "rad"};
  }
  if (task.angular_velocity) {
    double sum = 0;
    const FrameRange& range = task.angular_velocity->frames;
    for (int i = range.first; i <= range.last; ++i)
      sum += ((RotationVector(plan, frames, i) - RotationVector(plan, frames, i - 1)) / h -
              task.angular_velocity->angular_velocity).squaredNorm();
    errors["angular_velocity"] = {std::sqrt(sum / (range.last - range.first + 1)), "rad/s"};
  }
  if (task.waypoints) {
    double worst = 0;
    for (const Waypoint& waypoint : task.waypoints->points)
      worst = std::max(worst, (Com(plan, frames, waypoint.frame) - waypoint.point).norm());
    errors["waypoints"] = {worst, "m"};
  }
  return errors;
}

double Travel(const PlanProblem& plan, const Trajectory& frames) {
  return (Com(plan, frames, plan.num_frames) - Com(plan, frames, 0)).norm();
}


double LoadedForceThreshold(const PlanProblem& plan) {
  const double acceleration =
      std::max(plan.gravity.norm(), plan.body_size / (plan.t_end() * plan.t_end()));
  return kLoadedForceShare * plan.model->total_mass() * acceleration;
}

double WorldClearance(const PlanProblem& plan, const Eigen::VectorXd& p) {
  CHECK(plan.environment != nullptr);
  VertexEvaluation eval;
  plan.model->EvaluateVertices(p, plan.contact_candidates, Derivatives::kNone, &eval);
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < eval.positions.cols(); ++k)
    lowest = std::min(lowest, plan.environment->SignedDistance(eval.positions.col(k)));
  return lowest;
}

FlightMetrics ComputeFlightMetrics(const PlanProblem& plan, const Trajectory& frames) {
  FlightMetrics flight;
  const Eigen::VectorXd heights =
      Up(plan).transpose() * frames.middleRows<3>(plan.model->layout().c());
  flight.com_rise = heights.maxCoeff() - heights[0];
  if (plan.environment != nullptr) {
    int run = 0;
    for (int i = 0; i < frames.cols(); ++i) {
      flight.clearance.push_back(WorldClearance(plan, frames.col(i)));
      run = flight.clearance.back() > plan.contact_set.distance_threshold ? run + 1 : 0;
      flight.longest_flight = std::max(flight.longest_flight, run);
    }
  }
  return flight;
}

PlanMetrics ComputePlanMetrics(const PlanProblem& plan, const Trajectory& frames,
                               const PlanState& state) {
  PlanMetrics metrics;
  const ReducedModel& model = *plan.model;
  const int r = model.num_modes();
  const double mass = model.total_mass();
  const double acceleration =
      std::max(plan.gravity.norm(), plan.body_size / (plan.t_end() * plan.t_end()));
  const double force_scale = mass * acceleration;
  const double torque_scale = force_scale * plan.body_size;
  double sum = 0;
  for (int i = 0; i < plan.num_frames; ++i) {
    const EomResidual equations(model, plan.eom, MakeEomFrameData(plan, state, i, Eigen::VectorXd::Zero(r)),
                                i == 0);
    const Eigen::VectorXd g = equations.Force(EquationBlocks(frames, i).data());
    sum += (g.segment<3>(r) / force_scale).squaredNorm() +
           (g.segment<3>(r + 3) / torque_scale).squaredNorm();
  }
  metrics.rigid_residual_ratio = std::sqrt(sum / plan.num_frames);

  if (plan.environment != nullptr && !state.forces.empty()) {
    const double loaded = LoadedForceThreshold(plan);
    metrics.loaded_contact_distance_by_frame.assign(plan.num_frames,
                                                    std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < plan.num_frames; ++i) {
      if (state.contacts[i].empty()) continue;
      double& frame_distance = metrics.loaded_contact_distance_by_frame[i];
      std::vector<int> vertices;
      for (int c : state.contacts[i]) vertices.push_back(plan.contact_candidates[c]);
      VertexEvaluation eval;
      model.EvaluateVertices(frames.col(i + 1), vertices, Derivatives::kNone, &eval);
      bool has_loaded_contact = false;
      for (size_t k = 0; k < vertices.size(); ++k) {
        const std::optional<EnvironmentPoint> nearest = plan.environment->Query(eval.positions.col(k));
        if (!nearest) continue;
        const Eigen::Vector3d f = state.forces[i].col(state.contacts[i][k]);
        const double normal = nearest->normal.dot(f);
        const double tangential = (f - normal * nearest->normal).norm();
        metrics.max_cone_violation =
            std::max({metrics.max_cone_violation, -normal, tangential - plan.friction * normal});
        if (f.norm() > loaded) {
          has_loaded_contact = true;
          frame_distance = std::isnan(frame_distance)
                               ? nearest->signed_distance
                               : std::max(frame_distance, nearest->signed_distance);
          metrics.max_loaded_contact_distance =
              std::max(metrics.max_loaded_contact_distance, nearest->signed_distance);
        }
      }
      if (has_loaded_contact && WorldClearance(plan, frames.col(i + 1)) > kTouchingDistance)
        ++metrics.hover_frames;
    }
    metrics.slip = ComputeSlip(plan, frames, state, loaded);
  }
  metrics.task_errors = TaskErrors(plan, frames);

  FlightMetrics flight = ComputeFlightMetrics(plan, frames);
  metrics.com_rise = flight.com_rise;
  metrics.clearance = std::move(flight.clearance);
  metrics.longest_flight = flight.longest_flight;
  metrics.rotation_swept = RotationSwept(plan, frames);
  metrics.min_obstacle_clearance = MinObstacleClearance(plan, frames);
  return metrics;
}

}  // namespace deformplan
