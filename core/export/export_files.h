// A set of output files held in memory until all are made, so that a whole export is written
// (or not) in one WriteFilesAtomically call.
#ifndef DEFORMPLAN_CORE_EXPORT_EXPORT_FILES_H_
#define DEFORMPLAN_CORE_EXPORT_EXPORT_FILES_H_

#include <string>
#include <utility>
#include <vector>

namespace deformplan {

// (path relative to the export folder, contents) pairs.
using ExportFiles = std::vector<std::pair<std::string, std::string>>;

// "frame_0007" and the like: the stem every per-frame file uses.
std::string FrameStem(int frame);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_EXPORT_FILES_H_
