#include "core/base/child_process.h"

#include <fcntl.h>
#include <glog/logging.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <thread>

namespace deformplan {
namespace {

// The first byte the child sends says how to read the rest.
constexpr char kValueTag = 'V';
constexpr char kErrorTag = 'E';

bool WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// The process's current virtual memory size in bytes (first field of /proc/self/statm, in
// pages), or 0 if unknown.
double VirtualMemoryBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0;
  statm >> pages;
  return statm ? pages * static_cast<double>(sysconf(_SC_PAGESIZE)) : 0.0;
}

[[noreturn]] void RunChild(int fd, const std::function<StatusOr<std::string>()>& work,
                           const ChildProcessLimits& limits) {
  // A crash is an expected outcome here; a core file per bad input would only fill the disk.
  const rlimit no_core = {0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  const double max_bytes = VirtualMemoryBytes() + limits.max_extra_memory_bytes;
  const rlimit memory = {static_cast<rlim_t>(max_bytes), static_cast<rlim_t>(max_bytes)};
  setrlimit(RLIMIT_AS, &memory);
  std::string message(1, kErrorTag);
  try {
    StatusOr<std::string> result = work();
    if (result.ok()) {
      message[0] = kValueTag;
      message += result.value();
    } else {
      message += result.status().message();
    }
  } catch (const std::exception& e) {
    message += std::string("unexpected exception: ") + e.what();
  } catch (...) {
    message += "unexpected exception of unknown type";
  }
  const bool sent = WriteAll(fd, message.data(), message.size());
  close(fd);
  _exit(sent ? 0 : 1);
}

std::string ErrnoMessage(const std::string& action) { return action + ": " + std::strerror(errno); }

}  // namespace

bool ChildProcessLimits::IsValid(std::string* why) const {
  std::ostringstream out;
  if (!(std::isfinite(timeout_s) && timeout_s > 0)) {
    out << "ChildProcessLimits.timeout_s must be positive and finite, got " << timeout_s;
  } else if (!(std::isfinite(max_extra_memory_bytes) && max_extra_memory_bytes > 0)) {
    out << "ChildProcessLimits.max_extra_memory_bytes must be positive and finite, got "
        << max_extra_memory_bytes;
  } else {
    return true;
  }
  *why = out.str();
  return false;
}

StatusOr<std::string> RunInChildProcess(const std::string& what,
                                        const std::function<StatusOr<std::string>()>& work,
                                        const ChildProcessLimits& limits) {
  std::string why;
  CHECK(limits.IsValid(&why)) << why;
  int fds[2];
  // O_CLOEXEC: children forked concurrently by other threads must not inherit the write end,
  // or the read below would not see end-of-file when our child exits.
  if (pipe2(fds, O_CLOEXEC) != 0) return Status::Error(ErrnoMessage("cannot create a pipe"));
  // Unflushed stdio output would otherwise be copied into the child and printed twice.
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    const Status error = Status::Error(ErrnoMessage("cannot fork " + what));
    close(fds[0]);
    close(fds[1]);
    return error;
  }
  if (pid == 0) {
    close(fds[0]);
    RunChild(fds[1], work, limits);
  }
  close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.timeout_s));
  auto remaining_ms = [&deadline] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  };

  // Read until end-of-file (the child exited or closed the pipe) or the deadline.
  std::string received;
  bool read_failed = false;
  char buffer[1 << 16];
  while (remaining_ms() > 0) {
    pollfd p = {fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(remaining_ms(), 1000)));
    if (ready == 0 || (ready < 0 && errno == EINTR)) continue;
    const ssize_t n = ready < 0 ? -1 : read(fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      read_failed = n < 0;
      break;
    }
    received.append(buffer, static_cast<size_t>(n));
  }
  close(fds[0]);

  // Reap the child; it exits right after closing the pipe, but never wait past the deadline.
  int status = 0;
  bool reaped = false;
  while (!reaped && remaining_ms() > 0) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    reaped = r == pid || (r < 0 && errno != EINTR);
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!reaped) {
    kill(pid, SIGKILL);
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::ostringstream out;
    out << what << " did not finish within " << limits.timeout_s << " s and was stopped";
    return Status::Error(out.str());
  }

  std::ostringstream out;
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    out << what << " crashed (signal " << signal_number << ": " << strsignal(signal_number) << ")";
    return Status::Error(out.str());
  }
  if (read_failed || received.empty() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    out << what << " exited with status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1)
        << " without a complete result";
    return Status::Error(out.str());
  }
  if (received[0] == kErrorTag) return Status::Error(received.substr(1));
  CHECK_EQ(received[0], kValueTag) << "corrupt reply from the child process";
  return received.substr(1);
}

}  // namespace deformplan
