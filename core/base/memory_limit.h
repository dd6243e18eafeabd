// Size limits decided before allocating: a job whose estimate exceeds the memory it may use is
// refused with the estimate, instead of dying on bad_alloc (or swapping) hours later.
#ifndef DEFORMPLAN_CORE_BASE_MEMORY_LIMIT_H_
#define DEFORMPLAN_CORE_BASE_MEMORY_LIMIT_H_

#include <string>

#include "core/base/status.h"

namespace deformplan {

// The machine's physical memory, bytes.
double PhysicalMemoryBytes();

// OK when `estimate_bytes` fits `limit_bytes` (≤ 0: PhysicalMemoryBytes()); otherwise the error
// says "<what> needs about X GB, more than the Y GB <limit's origin>".
Status CheckMemoryEstimate(const std::string& what, double estimate_bytes, double limit_bytes);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_MEMORY_LIMIT_H_
