// Fuzzes the scene loader (core/scene/scene.h: ParseScene, the strict JSON parser, the schema's
// ranges and every derived check) on arbitrary text: it must return a Status, never crash.
#include <cstdint>
#include <string>

#include "core/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Mesh paths resolve against a folder that does not exist: the loader must not read files.
  (void)deformplan::ParseScene(text, "/nonexistent-fuzz-dir", "fuzz.json");
  return 0;
}
