#include "core/base/output_folder.h"

#include <filesystem>
#include <system_error>

namespace deformplan {

Status CreateOutputFolder(const std::string& path) {
  std::error_code error;
  // Also an error when a file, not a folder, has the name ("Not a directory").
  std::filesystem::create_directories(path, error);
  if (!error) return Status::Ok();
  return Status::Error("cannot create the folder " + path + " (" + error.message() + ")");
}

}  // namespace deformplan
