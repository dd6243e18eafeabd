#include "core/study/slurm_batch.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"
#include "core/base/output_folder.h"
#include "core/study/process_group.h"

namespace deformplan {
namespace {

std::string BatchFile(const std::string& dir, int number, const char* extension) {
  return dir + "/slurm/batch_" + std::to_string(number) + extension;
}

// A word for the shell: single quotes, each ' written as '\''.
std::string ShellQuote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string Seconds(double s) {
  std::ostringstream text;
  text << s;
  return text.str();
}

}  // namespace

bool SlurmSubmitOptions::IsValid(std::string* why) const {
  if (!(time_per_run_s > 0)) {
    *why = "--time-per-run is required and must be > 0 (e.g. 90s, 20m, 1h)";
    return false;
  }
  if (!(kill_grace_s >= 0 && kill_grace_s <= 600)) {
    *why = "kill grace = " + Seconds(kill_grace_s) + " s is outside [0, 600]";
    return false;
  }
  if (runs_per_task < 1 || runs_per_task > 10000) {
    *why = "--runs-per-task = " + std::to_string(runs_per_task) + " is outside [1, 10000]";
    return false;
  }
  if (max_parallel < 0) {
    *why = "--max-parallel = " + std::to_string(max_parallel) + " is negative (0 = no limit)";
    return false;
  }
  for (const std::string& arg : sbatch_args) {
    if (arg.rfind("--", 0) != 0 || arg.find_first_of("\n\r") != std::string::npos) {
      *why = "--sbatch-arg '" + arg + "' is not one sbatch option of the form --name[=value]";
      return false;
    }
  }
  return true;
}

SlurmBatch GroupIntoTasks(int number, const std::vector<int>& indices,
                          const SlurmSubmitOptions& options) {
  SlurmBatch batch;
  batch.number = number;
  for (size_t k = 0; k < indices.size(); ++k) {
    if (k % options.runs_per_task == 0) batch.tasks.emplace_back();
    batch.tasks.back().push_back(indices[k]);
  }
  return batch;
}

int NextBatchNumber(const std::string& dir) {
  static const std::regex kName(R"(batch_(\d{1,9})\.tasks)");
  int next = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/slurm", error)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, match, kName)) next = std::max(next, std::stoi(match[1]) + 1);
  }
  return next;
}

std::string BatchScriptPath(const std::string& dir, int number) {
  return BatchFile(dir, number, ".sbatch");
}

StatusOr<std::string> SbatchScript(const StudyManifest& m, const SlurmBatch& batch,
                                   const SlurmSubmitOptions& o, const std::string& sweep) {
  std::string why;
  CHECK(o.IsValid(&why)) << why;
  CHECK(!batch.tasks.empty());
  // sbatch reads #SBATCH lines itself, without shell quoting.
  if (m.dir.find_first_of(" \t'\"\\") != std::string::npos)
    return Status::Error("study folder '" + m.dir +
                         "': a folder for Slurm must have no blanks, quotes or backslashes in its path");
  size_t most_runs = 0;
  for (const std::vector<int>& task : batch.tasks) most_runs = std::max(most_runs, task.size());
  // The backstop: every run of the fullest task at its deadline plus its kill grace, and a
  // minute for start-up, in whole minutes as Slurm counts them.
  const int minutes = static_cast<int>(
      std::ceil((most_runs * (o.time_per_run_s + o.kill_grace_s) + 60) / 60));
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# deformplan_sweep submit: batch " << batch.number << " of the study in " << m.dir << ",\n"
    << "# " << batch.tasks.size() << " array tasks of up to " << most_runs << " runs (the lines of "
    << "batch_" << batch.number << ".tasks).\n"
    << "# Each run has its own deadline of " << o.time_per_run_s << " s; --time is Slurm's backstop.\n"
    << "#SBATCH --job-name=deformplan_sweep\n"
    << "#SBATCH --array=0-" << batch.tasks.size() - 1;
  if (o.max_parallel > 0) s << "%" << o.max_parallel;
  s << "\n#SBATCH --time=" << minutes << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << m.dir << "/slurm/batch_" << batch.number << "_task_%a.out\n";
  for (const std::string& arg : o.sbatch_args) s << "#SBATCH " << arg << "\n";
  s << "exec " << ShellQuote(sweep) << " run-task " << ShellQuote(m.dir) << " --batch="
    << batch.number << " --index=\"$SLURM_ARRAY_TASK_ID\" --time_per_run=" << o.time_per_run_s
    << " --kill_grace=" << o.kill_grace_s << "\n";
  return s.str();
}

Status WriteSlurmBatch(const std::string& dir, const SlurmBatch& batch, const std::string& script) {
  if (Status made = CreateOutputFolder(dir + "/slurm"); !made.ok()) return made;
  std::ostringstream tasks;
  for (const std::vector<int>& task : batch.tasks) {
    for (size_t k = 0; k < task.size(); ++k) tasks << (k ? " " : "") << task[k];
    tasks << "\n";
  }
  return WriteFilesAtomically({{BatchFile(dir, batch.number, ".tasks"), tasks.str()},
                               {BatchScriptPath(dir, batch.number), script}});
}

StatusOr<std::vector<int>> ReadBatchTask(const StudyManifest& m, int number, int task) {
  const std::string path = BatchFile(m.dir, number, ".tasks");
  StatusOr<std::string> text = ReadWholeFile(path, 16 << 20);
  if (!text.ok()) return Status::Error("batch " + text.status().message());
  std::istringstream lines(text.value());
  std::string line;
  for (int k = 0; k <= task; ++k) {
    if (!std::getline(lines, line))
      return Status::Error(path + ": no array task " + std::to_string(task));
  }
  std::vector<int> indices;
  std::istringstream words(line);
  for (std::string word; words >> word;) {
    char* end = nullptr;
    const long index = std::strtol(word.c_str(), &end, 10);
    if (*end != '\0' || index < 0 || index >= static_cast<long>(m.runs.size()))
      return Status::Error(path + ": task " + std::to_string(task) + ": '" + word +
                           "' is not a run index of the manifest");
    indices.push_back(static_cast<int>(index));
  }
  return indices;
}

StatusOr<std::string> SubmitSlurmBatch(const std::string& dir, int number) {
  StatusOr<std::string> out = CaptureProgramOutput({"sbatch", "--parsable", BatchScriptPath(dir, number)});
  if (!out.ok()) return out.status();
  // --parsable prints "<job id>" or "<job id>;<cluster>".
  static const std::regex kJob(R"(\s*(\d+)(;\S*)?\s*)");
  std::smatch match;
  if (!std::regex_match(out.value(), match, kJob))
    return Status::Error("sbatch printed '" + out.value() + "', not a job id");
  const std::string job = match[1];
  if (Status s = WriteFilesAtomically({{BatchFile(dir, number, ".job"), job + "\n"}}); !s.ok()) return s;
  return job;
}

std::map<int, std::string> SubmittedSlurmTasks(const StudyManifest& m) {
  std::map<int, std::string> latest;
  for (int number = 0; number < NextBatchNumber(m.dir); ++number) {
    StatusOr<std::string> job = ReadWholeFile(BatchFile(m.dir, number, ".job"), 256);
    if (!job.ok()) continue;  // Written but not submitted (--dry-run), or sbatch failed.
    std::string id = job.value();
    while (!id.empty() && std::isspace(static_cast<unsigned char>(id.back()))) id.pop_back();
    for (int task = 0;; ++task) {
      StatusOr<std::vector<int>> runs = ReadBatchTask(m, number, task);
      if (!runs.ok()) break;
      for (int index : runs.value()) latest[index] = id + "_" + std::to_string(task);
    }
  }
  return latest;
}

std::optional<std::set<std::string>> LiveSlurmTasks() {
  StatusOr<std::string> out = CaptureProgramOutput({"squeue", "--noheader", "--array", "--format=%i"});
  if (!out.ok()) return std::nullopt;
  std::set<std::string> tasks;
  std::istringstream lines(out.value());
  for (std::string id; lines >> id;) tasks.insert(id);
  return tasks;
}

}  // namespace deformplan
