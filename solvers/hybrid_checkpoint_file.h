// The checkpoint file of deformplan_optimize (checkpoint.bin in --out): a HybridCheckpoint and
// the provenance of the run that wrote it, in the little-endian format of core/base/binary_io.h
// behind a magic, a version, and the payload's size and FNV-1a checksum, so that a truncated or
// corrupted file is refused instead of resuming from garbage.
#ifndef DEFORMPLAN_SOLVERS_HYBRID_CHECKPOINT_FILE_H_
#define DEFORMPLAN_SOLVERS_HYBRID_CHECKPOINT_FILE_H_

#include <cstdint>
#include <string>

#include "core/base/binary_io.h"
#include "core/base/status.h"
#include "solvers/hybrid_checkpoint.h"

namespace deformplan {

// What makes a resumed run compute the same iterations as the one that wrote the checkpoint.
struct CheckpointProvenance {
  std::string scene;        // The resolved scene as JSON (SceneToJson, flag overrides applied).
  uint64_t body_hash = 0;   // FNV-1a of the body file's bytes (loaded or precomputed).
  // The result-changing settings that are not scene keys, as "name=value" lines.
  std::string settings;
};

// The file's frame (magic, version, kind); the fuzz target frames arbitrary payloads with it.
BinaryFileFormat HybridCheckpointFileFormat();

std::string SerializeHybridCheckpoint(const CheckpointProvenance& provenance,
                                      const HybridCheckpoint& checkpoint);

struct CheckpointFile {
  CheckpointProvenance provenance;
  HybridCheckpoint checkpoint;
};

// Parses a checkpoint; the error starts with `name` (the file) and says what is wrong: bad
// magic, another version, truncated, checksum mismatch, a non-finite value or a bad field.
// Sizes against the plan are checked when the run restores it (RunHybridOptimizer).
StatusOr<CheckpointFile> DeserializeHybridCheckpoint(const std::string& bytes,
                                                     const std::string& name);

// Ok when `stored` (from the file `name`) matches `current`; otherwise the error names the
// file and what differs: the scene (its first differing key, with both values), the body, or
// the settings (with both values).
Status CheckCheckpointProvenance(const CheckpointProvenance& stored,
                                 const CheckpointProvenance& current, const std::string& name);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_HYBRID_CHECKPOINT_FILE_H_
