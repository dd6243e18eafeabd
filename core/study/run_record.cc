#include "core/study/run_record.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/scene/strict_json.h"

namespace deformplan {
namespace {

using Json = nlohmann::ordered_json;

// The record's JSON, or nullopt when the file does not exist.
StatusOr<std::optional<Json>> ReadRecord(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::optional<Json>();
  StatusOr<std::string> text = ReadWholeFile(path, 1 << 20);
  if (!text.ok()) return text.status();
  StatusOr<Json> doc = ParseStrictJson(text.value(), path);
  if (!doc.ok()) return doc.status();
  if (!doc.value().is_object()) return Status::Error(path + ": a run record is a JSON object");
  return std::optional<Json>(std::move(doc).value());
}

}  // namespace

const char* ToString(RunState state) {
  switch (state) {
    case RunState::kPending: return "pending";
    case RunState::kQueued: return "queued";
    case RunState::kRunning: return "running";
    case RunState::kOk: return "ok";
    case RunState::kFailed: return "failed";
    case RunState::kTimeout: return "timeout";
    case RunState::kLost: return "lost";
  }
  LOG(FATAL) << "unhandled RunState " << static_cast<int>(state);
  return "";
}

Status WriteRunResult(const std::string& run_folder, const RunResult& r) {
  const Json doc = {{"state", ToString(r.state)},   {"exit_code", r.exit_code},
                    {"signal", r.signal},           {"wall_seconds", r.wall_seconds},
                    {"message", r.message}};
  return WriteFilesAtomically({{run_folder + "/result.json", doc.dump(2) + "\n"}});
}

StatusOr<std::optional<RunResult>> ReadRunResult(const std::string& run_folder) {
  const std::string path = run_folder + "/result.json";
  StatusOr<std::optional<Json>> doc = ReadRecord(path);
  if (!doc.ok()) return doc.status();
  if (!doc.value()) return std::optional<RunResult>();
  const Json& j = *doc.value();
  RunResult r;
  const Json state = j.value("state", Json());
  if (state == "ok") r.state = RunState::kOk;
  else if (state == "failed") r.state = RunState::kFailed;
  else if (state == "timeout") r.state = RunState::kTimeout;
  else return Status::Error(path + ": state " + state.dump() + " is not ok, failed or timeout");
  if (!j.contains("exit_code") || !j["exit_code"].is_number_integer() || !j.contains("signal") ||
      !j["signal"].is_number_integer() || !j.contains("wall_seconds") ||
      !j["wall_seconds"].is_number())
    return Status::Error(path + ": exit_code, signal or wall_seconds is missing or not a number");
  r.exit_code = j["exit_code"];
  r.signal = j["signal"];
  r.wall_seconds = j["wall_seconds"];
  r.message = j.value("message", "");
  return std::optional<RunResult>(r);
}

Status WriteRunStart(const std::string& run_folder, const RunStart& s) {
  const Json doc = {{"host", s.host}, {"pid", s.pid}, {"slurm_task", s.slurm_task}};
  return WriteFilesAtomically({{run_folder + "/started.json", doc.dump(2) + "\n"}});
}

StatusOr<std::optional<RunStart>> ReadRunStart(const std::string& run_folder) {
  const std::string path = run_folder + "/started.json";
  StatusOr<std::optional<Json>> doc = ReadRecord(path);
  if (!doc.ok()) return doc.status();
  if (!doc.value()) return std::optional<RunStart>();
  const Json& j = *doc.value();
  if (!j.contains("host") || !j["host"].is_string() || !j.contains("pid") ||
      !j["pid"].is_number_integer() || !j.contains("slurm_task") || !j["slurm_task"].is_string())
    return Status::Error(path + ": host, pid or slurm_task is missing or malformed");
  return std::optional<RunStart>(RunStart{j["host"], j["pid"], j["slurm_task"]});
}

StatusOr<RunState> RunStateOf(const std::string& run_folder,
                              const std::optional<std::set<std::string>>& live_slurm_tasks) {
  StatusOr<std::optional<RunResult>> result = ReadRunResult(run_folder);
  if (!result.ok()) return result.status();
  if (result.value()) return result.value()->state;
  StatusOr<std::optional<RunStart>> start = ReadRunStart(run_folder);
  if (!start.ok()) return start.status();
  if (!start.value()) return RunState::kPending;
  const RunStart& s = *start.value();
  if (!s.slurm_task.empty()) {
    if (!live_slurm_tasks) return RunState::kRunning;
    return live_slurm_tasks->count(s.slurm_task) ? RunState::kRunning : RunState::kLost;
  }
  // kill(pid, 0) probes existence; EPERM means it exists but belongs to someone else.
  const bool alive = s.host == HostName() && s.pid > 0 &&
                     (::kill(s.pid, 0) == 0 || errno == EPERM);
  return alive ? RunState::kRunning : RunState::kLost;
}

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace deformplan
