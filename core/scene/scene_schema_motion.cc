// Gravity, the time discretization and the start: the initial pose and starting trajectory.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {

std::vector<SchemaEntry> MotionSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"gravity", T::kVector3, "[0, 0, -9.81]", Rate(), nullptr, "m/s^2", "Gravitational acceleration."},
    {"horizon", T::kObject, nullptr, Any(), nullptr, "", "The time discretization."},
    {"horizon.frames", T::kInteger, "40", Closed(1, 100000), nullptr, "",
     "Number of time steps T; frames are 0..T."},
    {"horizon.time_step", T::kNumber, "0.025", Closed(1e-5, 1), nullptr, "s", "Time step h."},
    {"initial", T::kObject, nullptr, Any(), nullptr, "",
     "Initial pose p_0 (deformation u_0 = 0, at rest)."},
    {"initial.translation", T::kVector3, "[0, 0, 0]", Length(), nullptr, "m",
     "Centre of mass c_0."},
    {"initial.rotation", T::kVector3, "[0, 0, 0]", Angle(), nullptr, "rad",
     "Rotation vector w_0."},
    {"initial.on_ground", T::kBool, "false", Any(), nullptr, "",
     "Place the body resting on the ground: its translation along the ground normal is set so "
     "that its lowest vertex (undeformed, at initial.rotation) is initial.ground_gap above "
     "the ground; initial.translation then gives only the position in the ground's plane. "
     "Needs environment.ground."},
    {"initial.ground_gap", T::kNumber, "0.001", Closed(0, 1), nullptr, "m",
     "With initial.on_ground: the lowest vertex's height above the ground."},
    {"initial.guess", T::kString, "\"static\"", Any(), "static|ballistic|wave|random", "",
     "Starting trajectory: static holds p_0 in every frame; ballistic puts the rest body on "
     "the free-flight arc whose apex is task.height (value, frame), resting before and after "
     "it (a jump's shape for the optimizer to make physical; needs task.height); wave bends "
     "the body in a travelling wave (initial.wave) and lets the fluid drag move it, head "
     "first toward task.com_target if there is one (a swimming stroke to start from; needs "
     "environment.fluid); random gives every frame after the first its own random pose "
     "(initial.random, drawn from initial.seed; chapter 4.4)."},
    {"initial.seed", T::kInteger, "0", Closed(0, 2147483647), nullptr, "",
     "Seed of every random draw of a run: the random start and the DMP's initial alpha and "
     "beta. The same seed gives the same run, bit for bit, at a fixed thread count."},
    {"initial.random", T::kObject, nullptr, Any(), nullptr, "",
     "The random poses of initial.guess = \"random\": uniform draws, independent per frame."},
    {"initial.random.amplitude", T::kNumber, "0.05", Closed(0, 1), nullptr, "",
     "Expected RMS vertex displacement of a frame's random deformation, as a fraction of "
     "the body size (bounding-box diagonal), shared equally by the modes."},
    {"initial.random.translation", T::kNumber, "0", AtLeast(0), nullptr, "m",
     "Largest random offset of the centre of mass from initial.translation, per axis."},
    {"initial.random.rotation", T::kNumber, "0", Closed(0, 3.14159265358979), nullptr, "rad",
     "Largest random offset of the rotation vector from initial.rotation, per axis."},
    {"initial.wave", T::kObject, nullptr, Any(), nullptr, "",
     "The travelling wave of initial.guess = \"wave\": lateral displacement "
     "A L s sin(2 pi f t - 2 pi s / lambda) at the fraction s of the length L from the head."},
    {"initial.wave.frequency", T::kNumber, "2", Closed(1e-3, 1e3), nullptr, "Hz", "Stroke frequency f."},
    {"initial.wave.amplitude", T::kNumber, "0.1", OpenClosed(0, 1), nullptr, "",
     "Lateral amplitude A at the tail, as a fraction of the body length."},
    {"initial.wave.wavelength", T::kNumber, "1", Closed(1e-2, 1e2), nullptr, "",
     "Wavelength lambda, as a multiple of the body length."},
    {"initial.wave.ramp_time", T::kNumber, "1", OpenClosed(0, 1e4), nullptr, "s",
     "The amplitude eases in from 0 over this time."},
  };
}

}  // namespace deformplan
