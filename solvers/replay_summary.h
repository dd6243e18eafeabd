// The figures of an open-loop replay as summary.json reports them (deformplan_simulate's
// summary, deformplan_optimize's "replay" entry).
#ifndef DEFORMPLAN_SOLVERS_REPLAY_SUMMARY_H_
#define DEFORMPLAN_SOLVERS_REPLAY_SUMMARY_H_

#include <nlohmann/json.hpp>

#include "solvers/controller_replay.h"

namespace deformplan {

// steps, requested_steps, all_converged, statuses {name: count}, newton_iterations_per_step,
// contact_solves_per_step (dual or QCQP), qcqp_solves_per_step (of them by the interior-point
// QCQP), max_halvings, wall_seconds, frames_per_second (simulated steps per
// wall second), real_time_factor (simulated seconds per wall second), travel (m), com_rise
// (m), longest_flight_frames (with an environment), and with a plan: plan.{com_gap (per
// frame), max_com_gap, final_com_gap, plan_travel, travel_ratio, travel_along_plan}.
nlohmann::ordered_json ReplaySummary(const ControllerReplay& replay, double time_step,
                                     bool has_environment);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_REPLAY_SUMMARY_H_
