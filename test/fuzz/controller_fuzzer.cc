// Fuzzes the controller reader (solvers/controller_json.h: ControllerFromJson) for both DMP
// kinds on arbitrary text: it must return a Status, never crash.
#include <cstdint>
#include <string>

#include "solvers/controller_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (deformplan::DmpKind kind : {deformplan::DmpKind::kPeriodic, deformplan::DmpKind::kNonPeriodic}) {
    deformplan::DmpShape shape;
    shape.kind = kind;
    shape.num_neurons = 3;
    shape.num_outputs = 2;
    (void)deformplan::ControllerFromJson(shape, text, "fuzz.json");
  }
  return 0;
}
