// A study's results side by side: one CSV row per run (its overrides, state, the sweep's wall
// time of the run as run_wall_seconds, and every scalar of its summary.json by dotted path),
// the best ok run by the study's ranking figure, and an SVG table of the runs with the best
// one marked.
#ifndef DEFORMPLAN_CORE_STUDY_STUDY_GATHER_H_
#define DEFORMPLAN_CORE_STUDY_STUDY_GATHER_H_

#include <optional>
#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/study/study_manifest.h"
#include "core/study/study_status.h"

namespace deformplan {

struct StudyGather {
  std::string csv;
  std::string svg;
  std::optional<int> best;  // Index of the best ok run; none when no ok run has the figure.
  double best_value = 0;    // Its ranking figure.
};

// Reads the summary.json of every ok run; an unreadable one is an error naming it. Runs that
// are not ok get their state and empty figures.
StatusOr<StudyGather> GatherStudy(const StudyManifest& manifest, const std::vector<RunStatusRow>& rows);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_STUDY_GATHER_H_
