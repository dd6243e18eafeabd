#include "solvers/airborne_frames.h"

#include <algorithm>

namespace deformplan {

int LongestAirborneRun(const std::vector<double>& clearance, double min_clearance) {
  int longest = 0;
  int run = 0;
  for (double distance : clearance) {
    run = distance >= min_clearance ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

}  // namespace deformplan
