// The jump's airborne criterion (issue 12): the longest run of frames in which every vertex is
// at least kAirborneClearance above the world. Unlike PlanMetrics::longest_flight it does not
// depend on the scene's contact distance ε1, so the figure means the same in every scene.
#ifndef DEFORMPLAN_SOLVERS_AIRBORNE_FRAMES_H_
#define DEFORMPLAN_SOLVERS_AIRBORNE_FRAMES_H_

#include <vector>

namespace deformplan {

// 1 cm: the clearance below which a frame does not count as airborne.
inline constexpr double kAirborneClearance = 0.01;

// `clearance`: per frame, the smallest signed distance of a contact candidate (every boundary
// vertex, hence every vertex: the lowest point of a tet mesh over a plane or a convex
// obstacle's surface is a boundary vertex) to the world, as FlightMetrics::clearance. Returns
// the longest run of consecutive frames with clearance ≥ min_clearance.
int LongestAirborneRun(const std::vector<double>& clearance,
                       double min_clearance = kAirborneClearance);

}  // namespace deformplan

#endif  // DEFORMPLAN_SOLVERS_AIRBORNE_FRAMES_H_
