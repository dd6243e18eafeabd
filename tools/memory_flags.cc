#include "tools/memory_flags.h"

#include <cmath>
#include <string>

#include <gflags/gflags.h>

DEFINE_double(max_memory_gb, 0,
              "Refuse, with the estimate, a precompute or (deformplan_optimize) a plan whose "
              "estimated memory exceeds this many GB (1e9 bytes); 0: the machine's physical "
              "memory.");

namespace deformplan {

StatusOr<double> MaxMemoryBytesFromFlags() {
  if (!(std::isfinite(FLAGS_max_memory_gb) && FLAGS_max_memory_gb >= 0))
    return Status::Error("--max_memory_gb = " + std::to_string(FLAGS_max_memory_gb) +
                         ": expected a finite value >= 0");
  return FLAGS_max_memory_gb * 1e9;
}

}  // namespace deformplan
