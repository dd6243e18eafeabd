#include "core/base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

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

}  // namespace

Status WriteFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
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
