// Wall and CPU time of one pipeline stage, for progress lines and reports.
#ifndef DEFORMPLAN_CORE_BASE_STAGE_TIMER_H_
#define DEFORMPLAN_CORE_BASE_STAGE_TIMER_H_

#include <chrono>
#include <ctime>
#include <string>

namespace deformplan {

struct StageTiming {
  std::string stage;
  double wall_seconds = 0.0;
  // Process CPU time (all threads) during the stage: above wall_seconds when the stage ran
  // in parallel, below it when the machine was busy with other work or the work ran in a child
  // process (the mesh importer's CPU time is not counted).
  double cpu_seconds = 0.0;
};

// Starts timing on construction.
class StageTimer {
 public:
  explicit StageTimer(std::string stage);
  StageTiming Elapsed() const;  // Since construction.

 private:
  std::string stage_;
  std::chrono::steady_clock::time_point wall_start_;
  std::clock_t cpu_start_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_STAGE_TIMER_H_
