#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <system_error>

namespace deformplan {
namespace {

Status ErrnoError(const std::string& path, const std::string& action) {
  return Status::Error(path + ": cannot " + action + ": " + std::strerror(errno));
}

// Creates or truncates `path` and writes `contents` to disk.
Status WriteAndSync(const std::string& path, const std::string& shown_path,
                    const std::string& contents) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return ErrnoError(shown_path, "create " + path);
  const char* data = contents.data();
  size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const Status error = ErrnoError(shown_path, "write " + path);
      close(fd);
      return error;
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  // fsync before rename: otherwise a power loss can leave the new name with empty contents.
  if (fsync(fd) != 0) {
    const Status error = ErrnoError(shown_path, "flush " + path);
    close(fd);
    return error;
  }
  if (close(fd) != 0) return ErrnoError(shown_path, "close " + path);
  return Status::Ok();
}

// What stands at `path` when it is not a file a rename could replace: a rename onto a folder
// fails only after the set's earlier files were renamed, and one onto a device (as root, onto
// /dev/null) would replace the device. "" when `path` is free or a regular file.
std::string Obstacle(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return "";
  if (std::filesystem::is_directory(status)) return "is a folder, not a file";
  return "is a device or other special file, not a regular file";
}

// Everything that can be known before the first rename, so that a set is all or nothing.
Status CheckDestinations(const std::vector<std::pair<std::string, std::string>>& files) {
  std::set<std::string> seen;
  for (const auto& [path, contents] : files) {
    if (const std::string why = Obstacle(path); !why.empty())
      return Status::Error(path + ": " + why + "; no file of this output set was written");
    std::error_code error;
    const std::string same = std::filesystem::weakly_canonical(path, error).string();
    if (!seen.insert(error ? path : same).second)
      return Status::Error(path + ": given for two outputs of one set; no file was written");
  }
  return Status::Ok();
}

}  // namespace

Status WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  if (Status destinations = CheckDestinations(files); !destinations.ok()) return destinations;
  const std::string suffix = ".tmp." + std::to_string(getpid());
  std::vector<std::string> temporaries;
  auto remove_temporaries = [&temporaries] {
    for (const std::string& t : temporaries) std::remove(t.c_str());
  };
  for (const auto& [path, contents] : files) {
    temporaries.push_back(path + suffix);
    const Status written = WriteAndSync(temporaries.back(), path, contents);
    if (!written.ok()) {
      remove_temporaries();
      return written;
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].first.c_str()) != 0) {
      const Status error = ErrnoError(files[i].first, "replace it with " + temporaries[i]);
      remove_temporaries();
      return error;
    }
  }
  return Status::Ok();
}

}  // namespace deformplan
