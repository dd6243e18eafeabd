#include "core/base/staged_file_set.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <utility>

#include <glog/logging.h>

#include "core/base/atomic_file.h"

namespace deformplan {

namespace fs = std::filesystem;

StatusOr<StagedFileSet> StagedFileSet::Create(const std::string& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error))
    return Status::Error(folder + ": not a folder to stage files in");
  const std::string staging = folder + "/.staging." + std::to_string(getpid());
  fs::remove_all(staging, error);
  if (!fs::create_directory(staging, error))
    return Status::Error(staging + ": cannot create the staging folder: " + error.message());
  return StagedFileSet(folder, staging);
}

StagedFileSet::StagedFileSet(StagedFileSet&& other) noexcept
    : folder_(std::move(other.folder_)),
      staging_(std::exchange(other.staging_, std::string())),
      names_(std::move(other.names_)) {}

StagedFileSet::~StagedFileSet() {
  if (staging_.empty()) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

Status StagedFileSet::Write(const std::string& name, const std::string& contents) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    return Status::Error("staged file name '" + name + "': expected a plain file name");
  if (Status written = WriteFilesAtomically({{staging_ + "/" + name, contents}}); !written.ok())
    return written;
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
  return Status::Ok();
}

Status StagedFileSet::Commit(const std::function<bool(const std::string& name)>& belongs_to_set) {
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || !belongs_to_set(name)) continue;
    if (std::find(names_.begin(), names_.end(), name) != names_.end()) continue;
    if (!fs::remove(entry.path(), error))
      return Status::Error(entry.path().string() + ": cannot remove the older file: " +
                           error.message());
  }
  if (error) return Status::Error(folder_ + ": cannot list it: " + error.message());
  CHECK(!staging_.empty()) << "StagedFileSet committed twice";
  for (const std::string& name : names_) {
    fs::rename(staging_ + "/" + name, folder_ + "/" + name, error);
    if (error)
      return Status::Error(folder_ + "/" + name + ": cannot move it into place: " +
                           error.message());
  }
  names_.clear();
  fs::remove_all(staging_, error);
  staging_.clear();
  return Status::Ok();
}

}  // namespace deformplan
