#include "solvers/seeded_multistart.h"

#include <algorithm>
#include <utility>

#include <glog/logging.h>

namespace deformplan {

bool SeededMultiStartOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (starts < 1)
    return fail("SeededMultiStartOptions.starts = " + std::to_string(starts) +
                " must be at least 1");
  if (probe_iterations < 1)
    return fail("SeededMultiStartOptions.probe_iterations = " + std::to_string(probe_iterations) +
                " must be at least 1");
  return true;
}

StatusOr<SeededMultiStartResult> RunSeededMultiStart(
    const PlanProblem& plan, const HybridOptions& options,
    const SeededMultiStartOptions& multistart, std::uint32_t seed, const SeededStart& make_start,
    const std::function<void(const OuterIterationLog&)>& progress) {
  std::string why;
  if (!multistart.IsValid(&why)) return Status::Error(why);
  SeededMultiStartResult out;
  if (multistart.starts == 1) {
    StatusOr<Trajectory> start = make_start(seed);
    if (!start.ok()) return start.status();
    out.start = std::move(start).value();
    StatusOr<HybridResult> run = RunHybridOptimizer(plan, options, out.start, progress);
    if (!run.ok()) return run.status();
    out.result = std::move(run).value();
    return out;
  }

  if (options.resume != nullptr)
    return Status::Error("a seeded multi-start (solver.starts > 1) cannot resume a checkpoint");
  // Neither the probes nor the continuation write checkpoints: a probe's state is not the
  // multi-start's, and the continuation's numbering starts after the probes'.
  HybridOptions probe = options;
  probe.checkpoint = nullptr;
  probe.outer_iterations = std::min(multistart.probe_iterations, options.outer_iterations);
  double probe_seconds = 0;
  for (int k = 0; k < multistart.starts; ++k) {
    probe.controller.init.seed = seed + static_cast<std::uint32_t>(k);
    if (multistart.spread_periods)
      probe.controller.multistart.initial_position = double(k) / (multistart.starts - 1);
    StatusOr<Trajectory> start = make_start(probe.controller.init.seed);
    if (!start.ok()) return start.status();
    StatusOr<HybridResult> run = RunHybridOptimizer(plan, probe, start.value(), nullptr);
    if (!run.ok()) return run.status();
    if (run.value().status == HybridStatus::kFailed ||
        run.value().status == HybridStatus::kNumericalError)
      return Status::Error("start " + std::to_string(k) + " (seed " +
                           std::to_string(probe.controller.init.seed) + "): " +
                           run.value().message);
    const double cost = run.value().log.empty() ? 0.0 : run.value().log.back().total_cost;
    LOG(INFO) << "multi-start: start " << k << " of " << multistart.starts << " (seed "
              << probe.controller.init.seed << "): cost " << cost << " after "
              << run.value().log.size() << " outer iterations";
    probe_seconds += run.value().wall_seconds;
    out.probe_costs.push_back(cost);
    if (k == 0 || cost < out.probe_costs[out.kept]) {
      out.kept = k;
      out.result = std::move(run).value();
      out.start = std::move(start).value();
    }
    if (options.stop_requested && options.stop_requested()) break;
  }
  for (OuterIterationLog& entry : out.result.log)
    if (progress) progress(entry);
  const int remaining = options.outer_iterations - static_cast<int>(out.result.log.size());
  const bool stopped = options.stop_requested && options.stop_requested();
  if (remaining <= 0 || stopped || out.result.status == HybridStatus::kConverged) {
    out.result.wall_seconds = probe_seconds;
    if (stopped) out.result.status = HybridStatus::kInterrupted;
    return out;
  }

  HybridOptions rest = probe;
  rest.outer_iterations = remaining;
  rest.controller.init.seed = seed + static_cast<std::uint32_t>(out.kept);
  rest.controller.fit_start = true;
  rest.continuation_iterations = 0;
  std::vector<OuterIterationLog> log = std::move(out.result.log);
  const int offset = static_cast<int>(log.size());
  // The touch-distance ramp goes on where the probe left it.
  PlanProblem rest_plan = plan;
  rest_plan.touch_distance = options.touch.DistanceAt(plan.touch_distance, offset);
  rest.touch.iterations = std::max(0, options.touch.iterations - offset);
  const std::string kept_event = "multi-start: kept start " + std::to_string(out.kept) + " of " +
                                 std::to_string(multistart.starts) + "; ";
  // The one place the continuation's entries are numbered on after the probe's: each is
  // renumbered as it is reported and kept as reported, so the progress lines and the result's
  // log (log.csv) are the same rows.
  const auto numbered = [&](const OuterIterationLog& entry) {
    log.push_back(entry);
    OuterIterationLog& shifted = log.back();
    shifted.iteration += offset;
    if (shifted.iteration == offset) shifted.event = kept_event + shifted.event;
    if (progress) progress(shifted);
  };
  StatusOr<HybridResult> run = RunHybridOptimizer(rest_plan, rest, out.result.frames, numbered);
  if (!run.ok()) return run.status();
  // The hybrid optimizer reports every entry it logs, once, as it logs it.
  CHECK_EQ(log.size(), offset + run.value().log.size());
  out.result = std::move(run).value();
  out.result.log = std::move(log);
  out.result.wall_seconds += probe_seconds;
  return out;
}

}  // namespace deformplan
