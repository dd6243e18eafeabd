// Fuzzes the checkpoint reader of deformplan_optimize --resume (solvers/hybrid_checkpoint_file.h:
// DeserializeHybridCheckpoint) on arbitrary bytes: it must return a Status, never crash. Input
// that does not start with the file's magic is taken as a payload and given a valid header
// (magic, version, size, checksum), so that the fuzzer reaches the field parser behind the
// checksum too.
#include <cstdint>
#include <cstring>
#include <string>

#include "core/base/binary_io.h"
#include "solvers/hybrid_checkpoint_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  constexpr char kMagic[16] = "DEFORMPLAN-CKPT";
  std::string bytes = input;
  if (input.compare(0, sizeof kMagic, std::string(kMagic, sizeof kMagic)) != 0) {
    deformplan::BinaryWriter header;
    header.WriteU32(1);
    header.WriteU64(input.size());
    header.WriteU64(deformplan::Fnv1a64(input.data(), input.size()));
    bytes = std::string(kMagic, sizeof kMagic) + header.bytes() + input;
  }
  (void)deformplan::DeserializeHybridCheckpoint(bytes, "fuzz.checkpoint");
  return 0;
}
