// Durations as users type them on the command line: "90", "90s", "20m", "1.5h".
#ifndef DEFORMPLAN_CORE_STUDY_DURATION_H_
#define DEFORMPLAN_CORE_STUDY_DURATION_H_

#include <string>

#include "core/base/status.h"

namespace deformplan {

// Seconds; a plain number is seconds. The error names `what` (e.g. "--time-per-run") and the
// text; zero, negative and non-finite durations are errors.
StatusOr<double> ParseDuration(const std::string& text, const std::string& what);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_DURATION_H_
