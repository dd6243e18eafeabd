#include "solvers/replay_summary.h"

#include <algorithm>

#include "solvers/airborne_frames.h"

namespace deformplan {

nlohmann::ordered_json ReplaySummary(const ControllerReplay& replay, double time_step,
                                     bool has_environment) {
  const ForwardSimulationResult& simulation = replay.simulation;
  const int steps = static_cast<int>(replay.frames.cols()) - 1;
  double iterations = 0, solves = 0, qcqp_solves = 0;
  int halvings = 0;
  for (const SimulationStep& step : simulation.steps) {
    iterations += step.newton_iterations;
    solves += step.contact_solves;
    qcqp_solves += step.qcqp_solves;
    halvings = std::max(halvings, step.halvings);
  }
  const double per_step = 1.0 / std::max(1, static_cast<int>(simulation.steps.size()));
  nlohmann::ordered_json json;
  json["steps"] = steps;
  json["requested_steps"] = replay.requested_steps;
  json["all_converged"] = simulation.AllConverged();
  json["statuses"] = simulation.StatusCounts();
  json["newton_iterations_per_step"] = iterations * per_step;
  json["contact_solves_per_step"] = solves * per_step;
  json["qcqp_solves_per_step"] = qcqp_solves * per_step;
  json["max_halvings"] = halvings;
  json["wall_seconds"] = simulation.seconds;
  json["cpu_seconds"] = simulation.cpu_seconds;
  const double seconds = std::max(simulation.seconds, 1e-9);
  json["frames_per_second"] = steps / seconds;
  json["real_time_factor"] = steps * time_step / seconds;
  json["travel"] = replay.travel;
  json["com_rise"] = replay.flight.com_rise;
  if (has_environment) {
    json["longest_flight_frames"] = replay.flight.longest_flight;
    json["airborne_frames"] = LongestAirborneRun(replay.flight.clearance);
  }
  if (replay.plan) {
    const PlanComparison& plan = *replay.plan;
    json["plan"] = {{"com_gap", plan.com_gaps},
                    {"max_com_gap", plan.max_com_gap},
                    {"final_com_gap", plan.final_com_gap},
                    {"plan_travel", plan.plan_travel},
                    {"travel_ratio", plan.travel_ratio},
                    {"travel_along_plan", plan.travel_along_plan}};
  }
  return json;
}

}  // namespace deformplan
