#include "core/study/study_status.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "core/study/slurm_batch.h"

namespace deformplan {

StatusOr<std::vector<RunStatusRow>> StudyStatus(
    const StudyManifest& m, const std::optional<std::set<std::string>>& live_slurm_tasks) {
  std::vector<RunStatusRow> rows;
  const std::map<int, std::string> submitted =
      live_slurm_tasks ? SubmittedSlurmTasks(m) : std::map<int, std::string>();
  for (const StudyRun& run : m.runs) {
    StatusOr<RunState> state = RunStateOf(m.RunFolder(run), live_slurm_tasks);
    if (!state.ok()) return state.status();
    StatusOr<std::optional<RunResult>> result = ReadRunResult(m.RunFolder(run));
    if (!result.ok()) return result.status();
    StatusOr<std::optional<RunStart>> start = ReadRunStart(m.RunFolder(run));
    if (!start.ok()) return start.status();
    rows.push_back({run.index, state.value(), result.value()});
    // Queued: its latest array task is alive and has not started it yet (an earlier attempt's
    // records stay until it does). Never an ok run: retry does not submit those.
    const auto task = submitted.find(run.index);
    if (task != submitted.end() && state.value() != RunState::kOk &&
        live_slurm_tasks->count(task->second) &&
        (!start.value() || start.value()->slurm_task != task->second))
      rows.back().state = RunState::kQueued;
  }
  return rows;
}

std::vector<int> RunsIn(const std::vector<RunStatusRow>& rows, const std::set<RunState>& states) {
  std::vector<int> indices;
  for (const RunStatusRow& row : rows)
    if (states.count(row.state)) indices.push_back(row.index);
  return indices;
}

std::string StatusReport(const StudyManifest& m, const std::vector<RunStatusRow>& rows) {
  std::ostringstream text;
  std::map<RunState, int> counts;
  for (const RunStatusRow& row : rows) {
    ++counts[row.state];
    const StudyRun& run = m.runs[row.index];
    char line[128];
    std::snprintf(line, sizeof line, "%4d  %s  %-8s", row.index, run.id.c_str(), ToString(row.state));
    text << line;
    if (row.result) {
      if (row.result->signal != 0) text << " signal " << row.result->signal;
      else if (row.result->exit_code >= 0) text << " exit " << row.result->exit_code;
      std::snprintf(line, sizeof line, " %8.1f s", row.result->wall_seconds);
      text << line;
    }
    for (const auto& [key, value] : run.overrides) text << "  " << key << "=" << value;
    if (row.result && !row.result->message.empty()) text << "  (" << row.result->message << ")";
    text << "\n";
  }
  bool first = true;
  for (RunState state : {RunState::kOk, RunState::kFailed, RunState::kTimeout, RunState::kLost,
                         RunState::kRunning, RunState::kQueued, RunState::kPending}) {
    if (!counts.count(state)) continue;
    text << (first ? "" : ", ") << counts[state] << " " << ToString(state);
    first = false;
  }
  text << "\n";
  return text.str();
}

}  // namespace deformplan
