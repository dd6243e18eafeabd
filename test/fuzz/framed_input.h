// Fuzz input for a reader of framed binary files (core/base/binary_io.h: magic, version, size,
// checksum). Input that does not start with the format's magic is taken as a payload and given a
// valid frame, so that the fuzzer reaches the field parser behind the checksum as well as the
// frame checks (input that starts with the magic is passed through as is).
#ifndef DEFORMPLAN_TEST_FUZZ_FRAMED_INPUT_H_
#define DEFORMPLAN_TEST_FUZZ_FRAMED_INPUT_H_

#include <cstdint>
#include <cstring>
#include <string>

#include "core/base/binary_io.h"

namespace deformplan {

inline std::string FramedFuzzInput(const BinaryFileFormat& format, const uint8_t* data,
                                   size_t size) {
  std::string input(reinterpret_cast<const char*>(data), size);
  const size_t magic_size = std::strlen(format.magic) + 1;
  if (input.compare(0, magic_size, std::string(format.magic, magic_size)) == 0) return input;
  return FrameBinaryFile(format, input);
}

}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_FUZZ_FRAMED_INPUT_H_
