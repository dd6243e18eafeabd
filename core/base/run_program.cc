#include "core/base/run_program.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <glog/logging.h>

extern char** environ;

namespace deformplan {
namespace {

bool Executable(const std::string& path) { return access(path.c_str(), X_OK) == 0; }

// The last `lines` lines of `text`, without its trailing line breaks.
std::string Tail(std::string text, int lines) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  size_t start = text.size();
  for (int n = 0; n < lines; ++n) {
    if (start == 0) return text;
    start = text.rfind('\n', start - 1);
    if (start == std::string::npos) return text;
  }
  return text.substr(start + 1);
}

}  // namespace

std::string FindProgram(const std::string& program) {
  if (program.empty()) return "";
  if (program.find('/') != std::string::npos) return Executable(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (Executable(candidate)) return candidate;
  }
  return "";
}

Status RunProgram(const std::vector<std::string>& argv) {
  CHECK(!argv.empty());
  const std::string program = FindProgram(argv[0]);
  if (program.empty()) return Status::Error(argv[0] + ": program not found");
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0)
    return Status::Error(argv[0] + ": cannot make a pipe: " + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawned != 0) {
    close(pipe_fds[0]);
    return Status::Error(program + ": cannot start: " + std::strerror(spawned));
  }
  std::string output;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(pipe_fds[0], buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    output.append(buffer, static_cast<size_t>(n));
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return Status::Error(program + ": waitpid failed: " + std::strerror(errno));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return Status::Ok();
  std::ostringstream message;
  message << program;
  if (WIFEXITED(status))
    message << " exited with status " << WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    message << " ended by signal " << WTERMSIG(status) << " (" << strsignal(WTERMSIG(status)) << ")";
  const std::string tail = Tail(output, 5);
  if (!tail.empty()) message << ": " << tail;
  return Status::Error(message.str());
}

}  // namespace deformplan
