#include "core/base/memory_limit.h"

#include <unistd.h>

#include <cstdio>

namespace deformplan {

double PhysicalMemoryBytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

Status CheckMemoryEstimate(const std::string& what, double estimate_bytes, double limit_bytes) {
  const bool machine = !(limit_bytes > 0);
  const double limit = machine ? PhysicalMemoryBytes() : limit_bytes;
  if (estimate_bytes <= limit) return Status::Ok();
  char text[160];
  std::snprintf(text, sizeof text, " needs about %.3g GB, more than the %.3g GB %s",
                estimate_bytes / 1e9, limit / 1e9,
                machine ? "of this machine's memory" : "memory limit (--max_memory_gb)");
  return Status::Error(what + text);
}

}  // namespace deformplan
