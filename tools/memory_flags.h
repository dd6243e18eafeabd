// --max_memory_gb, for the tools whose jobs are sized up front (a body's precompute, a plan).
#ifndef DEFORMPLAN_TOOLS_MEMORY_FLAGS_H_
#define DEFORMPLAN_TOOLS_MEMORY_FLAGS_H_

#include "core/base/status.h"

namespace deformplan {

// --max_memory_gb in bytes (0: the machine's physical memory); an error for a negative or
// non-finite value, naming the flag.
StatusOr<double> MaxMemoryBytesFromFlags();

}  // namespace deformplan

#endif  // DEFORMPLAN_TOOLS_MEMORY_FLAGS_H_
