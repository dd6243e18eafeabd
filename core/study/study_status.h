// Where every run of a study stands, from its records (and, where squeue answers, the
// submitted batches' array tasks), and which runs each verb may start: run and submit take
// the pending ones, retry every run without an ok result that is neither queued nor running.
#ifndef DEFORMPLAN_CORE_STUDY_STUDY_STATUS_H_
#define DEFORMPLAN_CORE_STUDY_STUDY_STATUS_H_

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/study/run_record.h"
#include "core/study/study_manifest.h"

namespace deformplan {

struct RunStatusRow {
  int index;
  RunState state;
  std::optional<RunResult> result;  // Present for ok, failed and timeout.
};

// One row per run, in manifest order. `live_slurm_tasks` as for RunStateOf. An unreadable
// record is an error naming its file.
StatusOr<std::vector<RunStatusRow>> StudyStatus(
    const StudyManifest& manifest, const std::optional<std::set<std::string>>& live_slurm_tasks);

// The indices of the rows in one of `states`.
std::vector<int> RunsIn(const std::vector<RunStatusRow>& rows, const std::set<RunState>& states);

// Text for people: one line per run (index, id, state, exit code or signal, wall time,
// overrides), then the count of each state, e.g. "4 ok, 1 failed, 1 timeout".
std::string StatusReport(const StudyManifest& manifest, const std::vector<RunStatusRow>& rows);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_STUDY_STATUS_H_
