// A set of output files produced one at a time over a long run (e.g. the PNG frames of
// deformplan_render) that must appear all together or not at all: each file goes into a
// hidden staging folder inside the destination, and Commit() moves the whole set into place.
// A failure (or a kill) before Commit() leaves the destination's files as they were.
#ifndef DEFORMPLAN_CORE_BASE_STAGED_FILE_SET_H_
#define DEFORMPLAN_CORE_BASE_STAGED_FILE_SET_H_

#include <functional>
#include <string>
#include <vector>

#include "core/base/status.h"

namespace deformplan {

class StagedFileSet {
 public:
  // Creates the staging folder "<folder>/.staging.<pid>" (`folder` must exist).
  static StatusOr<StagedFileSet> Create(const std::string& folder);
  StagedFileSet(StagedFileSet&& other) noexcept;
  StagedFileSet& operator=(StagedFileSet&&) = delete;
  StagedFileSet(const StagedFileSet&) = delete;
  StagedFileSet& operator=(const StagedFileSet&) = delete;
  // Removes the staging folder and whatever is still in it.
  ~StagedFileSet();

  // Writes `name` (a plain file name, no folders) into the staging folder, atomically.
  // Not after Commit().
  Status Write(const std::string& name, const std::string& contents);

  // Moves every staged file to "<folder>/<name>", after deleting the destination's files for
  // which `belongs_to_set` is true and that this set does not hold (an older run's extra
  // frames), so the folder ends with exactly this set. Each move is a rename within one
  // folder tree, so atomic per file. The staging folder is then removed; commit once.
  Status Commit(const std::function<bool(const std::string& name)>& belongs_to_set);

 private:
  StagedFileSet(std::string folder, std::string staging)
      : folder_(std::move(folder)), staging_(std::move(staging)) {}

  std::string folder_;
  std::string staging_;  // Empty once moved from.
  std::vector<std::string> names_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_STAGED_FILE_SET_H_
