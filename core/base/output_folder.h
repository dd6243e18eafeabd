// Output folders are created before a long run starts, so that it never ends unable to write.
#ifndef DEFORMPLAN_CORE_BASE_OUTPUT_FOLDER_H_
#define DEFORMPLAN_CORE_BASE_OUTPUT_FOLDER_H_

#include <string>

#include "core/base/status.h"

namespace deformplan {

// Creates the folder `path` with its missing parents; OK when it already is a folder. The error
// names the path and the reason (a file in the way, no permission, …).
Status CreateOutputFolder(const std::string& path);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_OUTPUT_FOLDER_H_
