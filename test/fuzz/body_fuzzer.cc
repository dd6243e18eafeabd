// Fuzzes the body-file reader (core/body/body_file.h: DeserializeBody: magic, checksum, sizes,
// matrix consistency) on arbitrary bytes, framed or not (framed_input.h): it must return a
// Status, never crash.
#include <cstdint>

#include "core/body/body_file.h"
#include "test/fuzz/framed_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)deformplan::DeserializeBody(
      deformplan::FramedFuzzInput(deformplan::BodyFileFormat(), data, size), "fuzz.body");
  return 0;
}
