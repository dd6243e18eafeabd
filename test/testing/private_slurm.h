// A private single-node Slurm for tests: munged, slurmctld and slurmd started without systemd
// under one scratch folder (keys, sockets, state, logs, configuration; nothing in /etc), and
// stopped by the PIDs they wrote. SLURM_CONF points this process (and the tools it runs) at it.
#ifndef DEFORMPLAN_TEST_TESTING_PRIVATE_SLURM_H_
#define DEFORMPLAN_TEST_TESTING_PRIVATE_SLURM_H_

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "core/base/run_program.h"
#include "test/testing/tool_runner.h"

namespace deformplan {
namespace testing_util {

class PrivateSlurm {
 public:
  // The daemons the cluster needs; empty when all are installed.
  static std::string MissingPrograms() {
    std::string missing;
    for (const char* p : {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo"})
      if (FindProgram(p).empty() && FindProgram(std::string("/usr/sbin/") + p).empty())
        missing += std::string(missing.empty() ? "" : " ") + p;
    return missing;
  }

  explicit PrivateSlurm(const std::filesystem::path& dir) : dir_(dir) {}
  PrivateSlurm(const PrivateSlurm&) = delete;
  PrivateSlurm& operator=(const PrivateSlurm&) = delete;
  ~PrivateSlurm() { Stop(); }

  // Starts the three daemons and waits (up to 20 s) for the node to be idle; false with the
  // reason in `why` otherwise.
  bool Start(std::string* why) {
    namespace fs = std::filesystem;
    for (const char* sub : {"key", "run", "state", "spool", "log"}) fs::create_directories(dir_ / sub);
    fs::permissions(dir_ / "key", fs::perms::owner_all);  // munged refuses a readable key folder.
    const std::string d = dir_.string();
    const std::string conf = d + "/slurm.conf";
    setenv("SLURM_CONF", conf.c_str(), 1);
    if (!Shell("mungekey --create --keyfile=" + d + "/key/munge.key", why) ||
        !Shell("munged --socket=" + d + "/run/munge.socket --key-file=" + d + "/key/munge.key" +
                   " --pid-file=" + d + "/run/munged.pid --log-file=" + d + "/log/munged.log" +
                   " --seed-file=" + d + "/key/munged.seed",
               why))
      return false;
    std::ofstream(conf) << Config();
    if (!Shell("slurmctld -f " + conf + " -i", why) || !Shell("slurmd -f " + conf, why)) return false;
    for (int k = 0; k < 80; ++k) {
      if (Shell("sinfo -h -o %T | grep -qx idle", nullptr)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    *why = "the node did not become idle in 20 s; slurmctld log:\n" +
           ReadFile(dir_ / "log/slurmctld.log") + "\nslurmd log:\n" + ReadFile(dir_ / "log/slurmd.log");
    return false;
  }

  // Stops slurmd, slurmctld and munged by their PID files, each waited for up to 10 s.
  void Stop() {
    for (const char* daemon : {"slurmd", "slurmctld", "munged"}) {
      const std::filesystem::path pid_file = dir_ / "run" / (std::string(daemon) + ".pid");
      std::ifstream in(pid_file);
      int pid = 0;
      if (!(in >> pid) || pid <= 0) continue;
      ::kill(pid, SIGTERM);
      for (int k = 0; k < 100 && ::kill(pid, 0) == 0; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      std::filesystem::remove(pid_file);
    }
  }

  std::string Log(const char* name) const { return ReadFile(dir_ / "log" / name); }

 private:
  static bool Shell(const std::string& command, std::string* why) {
    const int status = std::system((command + " >/dev/null 2>&1").c_str());
    if (status == 0) return true;
    if (why != nullptr) *why = "'" + command + "' failed (status " + std::to_string(status) + ")";
    return false;
  }

  static std::string ShortHostName() {
    char name[256] = {};
    ::gethostname(name, sizeof name - 1);
    const std::string host = name;
    return host.substr(0, host.find('.'));
  }

  // One node on 127.0.0.1 with this machine's cores, root as SlurmUser, Linux process
  // tracking (no cgroups), fast scheduling, and no accounting database.
  std::string Config() const {
    const std::string d = dir_.string(), host = ShortHostName();
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    return "ClusterName=deformplan_test\n"
           "SlurmctldHost=" + host + "(127.0.0.1)\n"
           "SlurmctldPort=16817\nSlurmdPort=16818\nSlurmUser=root\n"
           "AuthType=auth/munge\nAuthInfo=socket=" + d + "/run/munge.socket\n"
           "StateSaveLocation=" + d + "/state\nSlurmdSpoolDir=" + d + "/spool\n"
           "SlurmctldPidFile=" + d + "/run/slurmctld.pid\nSlurmdPidFile=" + d + "/run/slurmd.pid\n"
           "SlurmctldLogFile=" + d + "/log/slurmctld.log\nSlurmdLogFile=" + d + "/log/slurmd.log\n"
           "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
           "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
           "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nMpiDefault=none\n"
           "ReturnToService=2\nSchedulerParameters=sched_interval=1\nMinJobAge=300\nKillWait=5\n"
           "NodeName=" + host + " NodeAddr=127.0.0.1 CPUs=" + std::to_string(cpus) +
           " RealMemory=1000 State=UNKNOWN\n"
           "PartitionName=debug Nodes=" + host + " Default=YES MaxTime=INFINITE State=UP\n";
  }

  std::filesystem::path dir_;
};

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_PRIVATE_SLURM_H_
