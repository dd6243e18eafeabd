#include "tools/checkpoint_flags.h"

#include <utility>

#include <gflags/gflags.h>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"

DEFINE_int32(checkpoint_every, 10,
             "Hybrid solver: write the full optimizer state to <out>/checkpoint.bin every this "
             "many outer iterations (0: only on SIGINT/SIGTERM), atomically; it is removed when "
             "the run finishes. Not written for solver.starts > 1 or --solver=lbfgs.");
DEFINE_bool(resume, false,
            "Continue the run whose <out>/checkpoint.bin is in --out (same scene, body, "
            "threads and result-changing flags, else refused); reaches the summary.json and "
            "log.csv of a run that was never stopped.");

namespace deformplan {

Status ValidateCheckpointFlags() {
  if (FLAGS_checkpoint_every < 0)
    return Status::Error("--checkpoint_every=" + std::to_string(FLAGS_checkpoint_every) +
                         " must be non-negative (0: only on SIGINT/SIGTERM)");
  return Status::Ok();
}

int CheckpointEveryFromFlags() { return FLAGS_checkpoint_every; }

bool ResumeFromFlags() { return FLAGS_resume; }

std::string CheckpointPath(const std::string& out) { return out + "/checkpoint.bin"; }

Status WriteCheckpoint(const std::string& path, const CheckpointProvenance& provenance,
                       const HybridCheckpoint& checkpoint) {
  return WriteFilesAtomically({{path, SerializeHybridCheckpoint(provenance, checkpoint)}});
}

StatusOr<HybridCheckpoint> ReadCheckpointToResume(const std::string& path,
                                                  const CheckpointProvenance& current) {
  StatusOr<std::string> bytes = ReadWholeFile(path);
  if (!bytes.ok()) return Status::Error("--resume: " + bytes.status().message());
  StatusOr<CheckpointFile> file = DeserializeHybridCheckpoint(bytes.value(), path);
  if (!file.ok()) return Status::Error("--resume: " + file.status().message());
  if (Status same = CheckCheckpointProvenance(file.value().provenance, current, path); !same.ok())
    return Status::Error("--resume: " + same.message());
  return std::move(file.value().checkpoint);
}

}  // namespace deformplan
