// --checkpoint_every and --resume of deformplan_optimize: where its checkpoint lives in --out,
// and its writing and checked reading (the file format: solvers/hybrid_checkpoint_file.h).
#ifndef DEFORMPLAN_TOOLS_CHECKPOINT_FLAGS_H_
#define DEFORMPLAN_TOOLS_CHECKPOINT_FLAGS_H_

#include <string>

#include "core/base/status.h"
#include "solvers/hybrid_checkpoint_file.h"

namespace deformplan {

// --checkpoint_every (≥ 0) and --resume; the error names the flag and its value.
Status ValidateCheckpointFlags();
int CheckpointEveryFromFlags();
bool ResumeFromFlags();

// <out>/checkpoint.bin.
std::string CheckpointPath(const std::string& out);

// Writes the checkpoint atomically (a temporary, then a rename: never half-written).
Status WriteCheckpoint(const std::string& path, const CheckpointProvenance& provenance,
                       const HybridCheckpoint& checkpoint);

// Reads the checkpoint to resume and checks that `current` run made it; the error starts with
// "--resume: " and names the file and the problem (missing, truncated, corrupt, another scene,
// body or settings).
StatusOr<HybridCheckpoint> ReadCheckpointToResume(const std::string& path,
                                                  const CheckpointProvenance& current);

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_CHECKPOINT_FLAGS_H_
