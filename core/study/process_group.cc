#include "core/study/process_group.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/base/run_program.h"

namespace deformplan {
namespace {

std::vector<char*> CArgv(const std::vector<std::string>& argv) {
  std::vector<char*> c;
  for (const std::string& a : argv) c.push_back(const_cast<char*>(a.c_str()));
  c.push_back(nullptr);
  return c;
}

std::string HowItEnded(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return std::string("signal ") + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "unknown wait status " + std::to_string(status);
}

}  // namespace

StatusOr<pid_t> StartProcessGroup(const ProcessSpec& spec) {
  CHECK(!spec.argv.empty());
  const int log = ::open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) return Status::Error(spec.log_path + ": cannot open the run's log: " + std::strerror(errno));
  // Built before fork: the child allocates nothing (another thread may hold malloc's lock).
  const std::vector<char*> argv = CArgv(spec.argv);
  const std::string exec_failed = spec.argv[0] + ": cannot execute: ";
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    return Status::Error(spec.argv[0] + ": fork failed: " + std::strerror(errno));
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // The parent died before prctl took effect.
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    for (const std::string& e : spec.env) ::putenv(const_cast<char*>(e.c_str()));
    ::execv(argv[0], argv.data());
    const char* reason = std::strerror(errno);
    // Nothing more to do if the log cannot be written.
    if (::write(2, exec_failed.data(), exec_failed.size()) < 0 ||
        ::write(2, reason, std::strlen(reason)) < 0 || ::write(2, "\n", 1) < 0) {
    }
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // Also in the parent: no race with an early EndProcessGroup.
  ::close(log);
  return pid;
}

int EndProcessGroup(pid_t leader, double grace_s) {
  ::kill(-leader, SIGTERM);
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (::waitpid(leader, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(-leader, SIGKILL);
      ::waitpid(leader, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(-leader, SIGKILL);  // Whatever else the group still holds.
  return status;
}

StatusOr<std::string> CaptureProgramOutput(const std::vector<std::string>& argv) {
  CHECK(!argv.empty());
  const std::string path = FindProgram(argv[0]);
  if (path.empty()) return Status::Error(argv[0] + ": not found on $PATH");
  char out_template[] = "/tmp/deformplan_capture_XXXXXX";
  char err_template[] = "/tmp/deformplan_capture_XXXXXX";
  const int out = ::mkstemp(out_template), err = ::mkstemp(err_template);
  if (out < 0 || err < 0) return Status::Error(argv[0] + ": cannot create a temporary file");
  std::vector<std::string> resolved = argv;
  resolved[0] = path;
  const std::vector<char*> c_argv = CArgv(resolved);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execv(c_argv[0], c_argv.data());
    ::_exit(127);
  }
  int status = 0;
  if (pid > 0) ::waitpid(pid, &status, 0);
  ::close(out);
  ::close(err);
  const auto slurp = [](const char* file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    ::unlink(file);
    return text.str();
  };
  const std::string stdout_text = slurp(out_template), stderr_text = slurp(err_template);
  if (pid < 0) return Status::Error(argv[0] + ": fork failed");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return Status::Error(argv[0] + " ended with " + HowItEnded(status) + ": " + stderr_text);
  return stdout_text;
}

}  // namespace deformplan
