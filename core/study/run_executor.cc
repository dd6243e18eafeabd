#include "core/study/run_executor.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "core/study/process_group.h"
#include "core/study/run_record.h"

namespace deformplan {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;

void RequestStop(int signal) { g_stop_signal = signal; }

struct ActiveRun {
  const StudyRun* run;
  pid_t pid;
  Clock::time_point start;
};

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// DEFORMPLAN_TEST_FAULTS parsed: run index → fault name.
std::map<int, std::string> TestFaults() {
  std::map<int, std::string> faults;
  const char* text = std::getenv("DEFORMPLAN_TEST_FAULTS");
  if (text == nullptr) return faults;
  std::istringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) continue;
    faults[std::atoi(item.substr(0, eq).c_str())] = item.substr(eq + 1);
  }
  return faults;
}

// How the run's process ended, as a result record.
RunResult ResultOf(const StudyManifest& m, const StudyRun& run, int status, double seconds) {
  RunResult r;
  r.wall_seconds = seconds;
  if (WIFSIGNALED(status)) {
    r.state = RunState::kFailed;
    r.signal = WTERMSIG(status);
    r.message = std::string("killed by signal ") + std::to_string(r.signal) + " (" +
                strsignal(r.signal) + ")";
    return r;
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (r.exit_code != 0) {
    r.state = RunState::kFailed;
    r.message = "exit code " + std::to_string(r.exit_code) + "; see log.txt";
  } else if (!std::filesystem::exists(m.OutFolder(run) + "/summary.json")) {
    r.state = RunState::kFailed;
    r.message = "exit code 0 but no summary.json";
  } else {
    r.state = RunState::kOk;
  }
  return r;
}

// After the group was ended: the optimizer stops on SIGTERM with the state so far, which
// its summary.json then holds.
RunResult TimeoutResult(const StudyManifest& m, const StudyRun& run, double seconds,
                        const std::string& why) {
  RunResult r;
  r.state = RunState::kTimeout;
  r.wall_seconds = seconds;
  r.message = why;
  if (std::filesystem::exists(m.OutFolder(run) + "/summary.json"))
    r.message += "; out/ holds the state at the stop";
  return r;
}

// Clears the run's old attempt, writes started.json and starts the optimizer.
StatusOr<pid_t> StartRun(const StudyManifest& m, const StudyRun& run, const RunExecutorOptions& o,
                         const std::map<int, std::string>& faults) {
  const std::string folder = m.RunFolder(run);
  std::error_code ignored;
  std::filesystem::remove(folder + "/result.json", ignored);
  std::filesystem::remove_all(m.OutFolder(run), ignored);
  if (Status s = WriteRunStart(folder, {HostName(), static_cast<int>(::getpid()), o.slurm_task});
      !s.ok())
    return s;
  ProcessSpec spec;
  spec.argv = {o.optimize, "--scene=" + m.SceneFile(run), "--out=" + m.OutFolder(run)};
  spec.log_path = folder + "/log.txt";
  if (const auto fault = faults.find(run.index); fault != faults.end())
    spec.env.push_back("DEFORMPLAN_TEST_FAULT=" + fault->second);
  return StartProcessGroup(spec);
}

void Count(const RunResult& r, ExecutionCounts* counts) {
  if (r.state == RunState::kOk) ++counts->ok;
  else if (r.state == RunState::kTimeout) ++counts->timeout;
  else ++counts->failed;
}

}  // namespace

bool RunExecutorOptions::IsValid(std::string* why) const {
  if (optimize.empty() || ::access(optimize.c_str(), X_OK) != 0) {
    *why = "the optimizer '" + optimize + "' is not an executable file";
    return false;
  }
  if (jobs < 1 || jobs > 256) {
    *why = "jobs = " + std::to_string(jobs) + " is outside [1, 256]";
    return false;
  }
  if (!(time_per_run_s > 0)) {
    *why = "time per run = " + std::to_string(time_per_run_s) + " s is not > 0";
    return false;
  }
  if (!(kill_grace_s >= 0 && kill_grace_s <= 600)) {
    *why = "kill grace = " + std::to_string(kill_grace_s) + " s is outside [0, 600]";
    return false;
  }
  return true;
}

void InstallStopSignalHandlers() {
  struct sigaction action = {};
  action.sa_handler = RequestStop;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(signal, &action, nullptr);
}

StatusOr<ExecutionCounts> ExecuteRuns(const StudyManifest& m, const std::vector<int>& indices,
                                      const RunExecutorOptions& o) {
  std::string why;
  CHECK(o.IsValid(&why)) << why;
  const std::map<int, std::string> faults = TestFaults();
  ExecutionCounts counts;
  std::vector<int> queue;
  for (int index : indices) {
    CHECK(index >= 0 && index < static_cast<int>(m.runs.size())) << "run index " << index;
    StatusOr<std::optional<RunResult>> old = ReadRunResult(m.RunFolder(m.runs[index]));
    if (old.ok() && old.value() && old.value()->state == RunState::kOk) ++counts.skipped;
    else queue.push_back(index);
  }
  std::vector<ActiveRun> active;
  const auto finish = [&](const ActiveRun& a, const RunResult& r) -> Status {
    Count(r, &counts);
    LOG(INFO) << "run " << a.run->index << " (" << a.run->id << "): " << ToString(r.state)
              << (r.message.empty() ? "" : ": " + r.message) << ", " << r.wall_seconds << " s";
    return WriteRunResult(m.RunFolder(*a.run), r);
  };
  size_t next = 0;
  while (next < queue.size() || !active.empty()) {
    if (g_stop_signal != 0) {
      const std::string why = std::string("runner stopped by ") + strsignal(g_stop_signal);
      for (const ActiveRun& a : active) {
        EndProcessGroup(a.pid, o.kill_grace_s);
        const RunResult r = TimeoutResult(m, *a.run, SecondsSince(a.start), why);
        if (Status s = finish(a, r); !s.ok()) return s;
      }
      return counts;
    }
    while (static_cast<int>(active.size()) < o.jobs && next < queue.size()) {
      const StudyRun& run = m.runs[queue[next++]];
      // Asked again at the start: another sweep on the same study may have done or started it
      // since the queue was made, and a finished or live run is never touched.
      const StatusOr<RunState> now = RunStateOf(m.RunFolder(run), std::nullopt);
      if (now.ok() && (now.value() == RunState::kOk || now.value() == RunState::kRunning)) {
        ++counts.skipped;
        continue;
      }
      const Clock::time_point start = Clock::now();
      StatusOr<pid_t> pid = StartRun(m, run, o, faults);
      if (!pid.ok()) {
        RunResult r;
        r.message = pid.status().message();
        if (Status s = finish({&run, 0, start}, r); !s.ok()) return s;
        continue;
      }
      active.push_back({&run, pid.value(), start});
    }
    for (size_t k = 0; k < active.size();) {
      const ActiveRun& a = active[k];
      int status = 0;
      RunResult r;
      if (::waitpid(a.pid, &status, WNOHANG) == a.pid) {
        ::kill(-a.pid, SIGKILL);  // Anything the optimizer left behind in its group.
        r = ResultOf(m, *a.run, status, SecondsSince(a.start));
      } else if (SecondsSince(a.start) > o.time_per_run_s) {
        EndProcessGroup(a.pid, o.kill_grace_s);
        std::ostringstream text;
        text << "deadline of " << o.time_per_run_s << " s";
        r = TimeoutResult(m, *a.run, SecondsSince(a.start), text.str());
      } else {
        ++k;
        continue;
      }
      if (Status s = finish(a, r); !s.ok()) return s;
      active.erase(active.begin() + k);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return counts;
}

}  // namespace deformplan
