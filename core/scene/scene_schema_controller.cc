// The DMP controller and its period multi-start.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> ControllerSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"controller", T::kObject, nullptr, Any(), nullptr, "", "The DMP controller D(t; W)."},
    {"controller.periodic", T::kBool, "true", Any(), nullptr, "",
     "Periodic (gaits) or non-periodic (one-shot motions) DMP."},
    {"controller.min_frequency", T::kNumber, "0.2", Closed(1e-3, 1e3), nullptr, "rad/s",
     "Periodic DMP: the lowest start 2 pi / tau of the period multi-start."},
    {"controller.frequency_step", T::kNumber, "0.2", Closed(1e-3, 1e3), nullptr, "rad/s",
     "Periodic DMP: spacing of the multi-start's 2 pi / tau grid (the seed's grid is 0.2, "
     "0.4, ..., 5). A gait faster than the grid's top, e.g. a 2 Hz swimming stroke "
     "(12.6 rad/s), needs a grid that reaches it."},
    {"controller.period_candidates", T::kInteger, "25", Closed(1, 1000), nullptr, "",
     "Periodic DMP: number of multi-start candidates."},
    {"controller.frequency_grid", T::kString, "\"auto\"", Any(), "auto|fixed", "",
     "Periodic DMP: fixed uses min_frequency and frequency_step; auto spaces the "
     "period_candidates evenly from two periods per horizon (4 pi / (T h)) up to the lower "
     "of the body's first modal frequency and a period of four frames (pi / (2 h)); see "
     "controller.grid_ceiling."},
    {"controller.grid_ceiling", T::kString, "\"first_mode\"", Any(), "first_mode|resolution", "",
     "Periodic DMP, frequency_grid auto: first_mode ends the grid at the lower of the first "
     "modal frequency and pi / (2 h); resolution at pi / (2 h) (a swimmer's thrust grows with "
     "stroke speed, its best strokes can lie above the first mode). A first mode below the "
     "grid's start (4 pi / (T h)) gives pi / (2 h) either way."},
    {"controller.excitation", T::kNumber, "0.05", Closed(0, 1), nullptr, "",
     "Size of the initial controller's output weights beta, as the static deformation "
     "(RMS vertex displacement, fraction of the body size) one neuron's draw causes; 0 "
     "keeps the seed's very small random beta. With fit_start = false it is the force that "
     "deforms a static start in the first P-step."},
    {"controller.initial_period", T::kNumber, "0", Closed(0, 1), nullptr, "",
     "Periodic DMP: which candidate of the period grid drives the first P-step of a start "
     "without fit_start, as a position in the grid (0: its first, the longest period; 1: its "
     "last). solver.spread_periods sets it per start."},
    {"controller.fit_start", T::kBool, "false", Any(), nullptr, "",
     "Fit the controller to the starting trajectory's controls in the first W-step (a wave "
     "start's stroke); false: the initial controller (phases 2 pi n / N, random alpha and "
     "beta) drives the first P-step, as in the seed."},
    {"controller.neurons", T::kInteger, "10", Closed(1, 1000), nullptr, "", "Number of neurons N."},
  };
}

}  // namespace deformplan
