#include "solvers/controller_replay.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include "solvers/forward_simulator.h"

namespace deformplan {

StatusOr<ControllerReplay> ReplayController(const PlanProblem& plan,
                                            const Eigen::VectorXd& dmp_parameters,
                                            const Trajectory& planned) {
  if (Status shape = CheckTrajectoryShape(plan, planned); !shape.ok()) return shape;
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
  ForwardSimulationOptions options;
  options.time_step = plan.time_step;
  options.friction = plan.friction;
  options.contact_distance = plan.contact_set.distance_threshold;
  StatusOr<ForwardSimulator> simulator = ForwardSimulator::Create(
      *plan.model, world, options, plan.contact_candidates, plan.external_force);
  if (!simulator.ok()) return simulator.status();
  StatusOr<ForwardSimulationResult> run = simulator.value().Run(
      plan.initial, plan.initial, MakeDmpController(dmp, dmp_parameters), plan.num_frames);
  if (!run.ok()) return run.status();

  ControllerReplay replay;
  replay.frames = std::move(run.value().trajectory);
  replay.all_converged = run.value().AllConverged();
  replay.report = run.value().BriefReport();
  const int c = plan.model->layout().c();
  const int last = static_cast<int>(replay.frames.cols()) - 1;
  for (int i = 0; i <= last; ++i) {
    const double gap = (replay.frames.col(i) - planned.col(i)).segment<3>(c).norm();
    replay.max_com_gap = std::max(replay.max_com_gap, gap);
    if (i == last) replay.final_com_gap = gap;
  }
  replay.replay_travel = (replay.frames.col(last) - replay.frames.col(0)).segment<3>(c).norm();
  replay.plan_travel = (planned.col(plan.num_frames) - planned.col(0)).segment<3>(c).norm();
  return replay;
}

}  // namespace deformplan
