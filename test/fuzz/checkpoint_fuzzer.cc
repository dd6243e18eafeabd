// Fuzzes the checkpoint reader of deformplan_optimize --resume (solvers/hybrid_checkpoint_file.h:
// DeserializeHybridCheckpoint) on arbitrary bytes, framed or not (framed_input.h): it must
// return a Status, never crash.
#include <cstdint>

#include "solvers/hybrid_checkpoint_file.h"
#include "test/fuzz/framed_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)deformplan::DeserializeHybridCheckpoint(
      deformplan::FramedFuzzInput(deformplan::HybridCheckpointFileFormat(), data, size),
      "fuzz.checkpoint");
  return 0;
}
