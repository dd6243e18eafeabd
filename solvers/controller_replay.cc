#include "solvers/controller_replay.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <utility>

namespace deformplan {
namespace {

Eigen::Vector3d Com(const PlanProblem& plan, const Trajectory& frames, int i) {
  return frames.col(i).segment<3>(plan.model->layout().c());
}

PlanComparison Compare(const PlanProblem& plan, const Trajectory& replay,
                       const Trajectory& planned) {
  PlanComparison comparison;
  const int shared = static_cast<int>(std::min(replay.cols(), planned.cols()));
  for (int i = 0; i < shared; ++i) {
    comparison.com_gaps.push_back((Com(plan, replay, i) - Com(plan, planned, i)).norm());
    comparison.max_com_gap = std::max(comparison.max_com_gap, comparison.com_gaps.back());
  }
  comparison.final_com_gap = comparison.com_gaps.back();
  const Eigen::Vector3d start = Com(plan, planned, 0);
  const Eigen::Vector3d planned_motion = Com(plan, planned, plan.num_frames) - start;
  comparison.plan_travel = planned_motion.norm();
  if (comparison.plan_travel == 0) return comparison;
  const Eigen::Vector3d direction = planned_motion / comparison.plan_travel;
  if (replay.cols() > plan.num_frames)
    comparison.travel_ratio = (Com(plan, replay, plan.num_frames) - start).dot(direction) /
                              comparison.plan_travel;
  comparison.travel_along_plan =
      (Com(plan, replay, static_cast<int>(replay.cols()) - 1) - start).dot(direction);
  return comparison;
}

}  // namespace

ForwardSimulationOptions SimulationOptionsFor(const PlanProblem& plan) {
  ForwardSimulationOptions options;
  options.time_step = plan.time_step;
  options.friction = plan.friction;
  options.contact_distance = plan.contact_set.distance_threshold;
  return options;
}

SimulationCoupling SimulationCouplingFor(const PlanProblem& plan) {
  SimulationCoupling coupling;
  coupling.contact_candidates = plan.contact_candidates;
  coupling.external_force = plan.external_force;
  coupling.kinetic.vertices = plan.eom.kinetic_vertices;
  coupling.kinetic.weights = plan.eom.kinetic_weights;
  if (plan.planar_normal)
    coupling.fixed_coordinates = OutOfPlaneCoordinates(plan.model->layout(), *plan.planar_normal);
  return coupling;
}

StatusOr<ControllerReplay> ReplayController(const PlanProblem& plan,
                                            const Eigen::VectorXd& dmp_parameters, int num_steps,
                                            const Trajectory* planned,
                                            const ForwardSimulationOptions* options) {
  if (planned != nullptr)
    if (Status shape = CheckTrajectoryShape(plan, *planned); !shape.ok()) return shape;
  const Dmp dmp(plan.dmp);
  if (dmp_parameters.size() != dmp.num_parameters()) {
    std::ostringstream message;
    message << "ReplayController: " << dmp_parameters.size() << " DMP parameters, the plan's DMP "
            << "has " << dmp.num_parameters();
    return Status::Error(message.str());
  }
  StatusOr<Environment> empty = Environment::Create(std::nullopt, {});
  if (!empty.ok()) return empty.status();
  const Environment& world = plan.environment ? *plan.environment : empty.value();
  StatusOr<ForwardSimulator> simulator = ForwardSimulator::Create(
      *plan.model, world, options ? *options : SimulationOptionsFor(plan),
      SimulationCouplingFor(plan));
  if (!simulator.ok()) return simulator.status();
  StatusOr<ForwardSimulationResult> run = simulator.value().Run(
      plan.initial, plan.initial, MakeDmpController(dmp, dmp_parameters), num_steps);
  if (!run.ok()) return run.status();

  ControllerReplay replay;
  replay.simulation = std::move(run).value();
  replay.frames = replay.simulation.trajectory;
  replay.requested_steps = num_steps;
  const int last = static_cast<int>(replay.frames.cols()) - 1;
  replay.travel = (Com(plan, replay.frames, last) - Com(plan, replay.frames, 0)).norm();
  replay.flight = ComputeFlightMetrics(plan, replay.frames);
  if (planned != nullptr) replay.plan = Compare(plan, replay.frames, *planned);
  return replay;
}

}  // namespace deformplan
