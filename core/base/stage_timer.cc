#include "core/base/stage_timer.h"

#include <utility>

namespace deformplan {

StageTimer::StageTimer(std::string stage)
    : stage_(std::move(stage)),
      wall_start_(std::chrono::steady_clock::now()),
      cpu_start_(std::clock()) {}

StageTiming StageTimer::Elapsed() const {
  StageTiming timing;
  timing.stage = stage_;
  timing.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  timing.cpu_seconds = static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC;
  return timing;
}

}  // namespace deformplan
