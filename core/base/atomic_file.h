// Writing output files so that a failure (full disk, bad path, crash mid-write) never leaves a
// half-written file under the final name: data goes to a temporary sibling, then is renamed.
#ifndef DEFORMPLAN_CORE_BASE_ATOMIC_FILE_H_
#define DEFORMPLAN_CORE_BASE_ATOMIC_FILE_H_

#include <string>
#include <utility>
#include <vector>

#include "core/base/status.h"

namespace deformplan {

// Writes every (path, contents) pair to "<path>.tmp.<pid>", flushes it to disk, and only when
// all are written renames them to their paths (each rename is atomic; a set of files is
// replaced file by file). Before writing it refuses a set in which a path is a folder or a
// device (/dev/null), or names the same file twice. On failure every temporary is removed, the
// existing files are left as they were, and the error names the file and the reason.
Status WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_ATOMIC_FILE_H_
