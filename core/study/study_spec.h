// A study file: one base scene, lists or ranges of values for scene keys (by dotted key path),
// and the summary figure that ranks the runs. Expanding it gives the cartesian product of the
// values, one set of scene overrides per run.
#ifndef DEFORMPLAN_CORE_STUDY_STUDY_SPEC_H_
#define DEFORMPLAN_CORE_STUDY_STUDY_SPEC_H_

#include <string>
#include <vector>

#include "core/base/status.h"
#include "core/scene/scene.h"

namespace deformplan {

// One varied key: "weights.eom": [1, 3, 10] or "solver.outer_iterations": "2..4".
struct StudyAxis {
  std::string key;                  // Dotted scene key path.
  std::vector<std::string> values;  // JSON text of each value, in the file's order.
};

enum class RankGoal {
  kMinimize,  // The best run has the smallest figure (costs, errors).
  kMaximize,  // The best run has the largest figure (com_rise, flight frames).
};

struct StudySpec {
  std::string source;      // The study file, for messages.
  std::string base_scene;  // Absolute path of the base scene file.
  std::vector<StudyAxis> axes;  // In the file's order; the first varies slowest.
  std::string rank_by;     // Dotted path of a number in each run's summary.json.
  RankGoal rank_goal;
};

// At most this many runs per study: a typo such as "0..1000000" is an error, not a million
// scene files.
inline constexpr int kMaxStudyRuns = 10000;

// Parses a study document (keys: base_scene, overrides, rank_by, rank_goal); relative paths
// resolve against `base_dir`. Errors start with `source` and name the key and value.
StatusOr<StudySpec> ParseStudySpec(const std::string& json_text, const std::string& base_dir,
                                   const std::string& source);
StatusOr<StudySpec> LoadStudySpec(const std::string& path);

// The cartesian product of the axes, the last axis varying fastest. Each override's origin
// names the study file and the key, e.g. "study.json: overrides.weights.eom[2]".
std::vector<std::vector<SceneOverride>> ExpandStudy(const StudySpec& spec);

const char* ToString(RankGoal goal);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_STUDY_SPEC_H_
