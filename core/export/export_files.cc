#include "core/export/export_files.h"

#include <cstdio>

namespace deformplan {

std::string FrameStem(int frame) {
  char stem[32];
  std::snprintf(stem, sizeof(stem), "frame_%04d", frame);
  return stem;
}

}  // namespace deformplan
