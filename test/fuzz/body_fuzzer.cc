// Fuzzes the body-file reader (core/body/body_file.h: DeserializeBody: magic, checksum, sizes,
// matrix consistency) on arbitrary bytes: it must return a Status, never crash.
#include <cstdint>
#include <string>

#include "core/body/body_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  (void)deformplan::DeserializeBody(bytes, "fuzz.body");
  return 0;
}
