// Fuzzes the trajectory reader (solvers/trajectory_csv.h: TrajectoryFromCsv: header, row
// numbers, numbers, the given start) for the tests' tiny contact plan on arbitrary text: it
// must return a Status, never crash.
#include <cstdint>
#include <string>

#include "solvers/trajectory_csv.h"
#include "test/testing/tiny_contact_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const deformplan::testing_util::TinyContactPlan* const scene =
      new deformplan::testing_util::TinyContactPlan();
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)deformplan::TrajectoryFromCsv(scene->plan, text, "fuzz.csv");
  return 0;
}
