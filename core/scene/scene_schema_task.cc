// The task terms C_OBJ and when summary.json calls them met.
#include "core/scene/scene_schema_sections.h"

#include "core/scene/scene_schema_ranges.h"

namespace deformplan {
namespace {

// A term's weight and its frame keys share their documentation.
constexpr char kWeightDoc[] = "Weight of this term in the objective.";
constexpr char kFrameDoc[] = "Frame index in [0, horizon.frames]; -1 means the last frame.";

}  // namespace

std::vector<SchemaEntry> TaskSchema() {
  using T = SchemaType;
  using namespace schema_range;  // Length(), Weight(), ...: the ranges by their short names.
  return {
    {"task", T::kObject, nullptr, Any(), nullptr, "", "Task terms C_OBJ; each is optional."},
    {"task.tolerance", T::kNumber, "0.1", Closed(0, 1), nullptr, "",
     "summary.json calls a task term met when its error is at most this fraction of its "
     "error at the static start (p_0 held in every frame: the distance asked)."},
    {"task.com_target", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Centre of mass at a point at one frame."},
    {"task.com_target.point", T::kVector3, nullptr, Length(), nullptr, "m", "Target point."},
    {"task.com_target.frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.com_target.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
    {"task.com_velocity", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Centre-of-mass velocity (c_i - c_{i-1}) / h over a range of frames."},
    {"task.com_velocity.velocity", T::kVector3, nullptr, Rate(), nullptr, "m/s", "Target velocity."},
    {"task.com_velocity.first_frame", T::kInteger, "1", AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.com_velocity.last_frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.com_velocity.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
    {"task.height", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Centre-of-mass height (along -gravity) at one frame, e.g. a jump."},
    {"task.height.value", T::kNumber, nullptr, Length(), nullptr, "m", "Target height."},
    {"task.height.frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.height.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
    {"task.clearance", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Every contact candidate at least `value` away from the world (ground and obstacles) "
     "over a range of frames: the body is airborne there, e.g. a jump's flight."},
    {"task.clearance.value", T::kNumber, nullptr, Distance(), nullptr, "m", "Minimum distance."},
    {"task.clearance.first_frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.clearance.last_frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.clearance.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
    {"task.orientation", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Orientation R(w_i) close to a target over a range of frames (upright: target 0)."},
    {"task.orientation.target", T::kVector3, "[0, 0, 0]", Angle(), nullptr, "rad",
     "Target rotation vector; [0, 0, 0] keeps the rest orientation (upright)."},
    {"task.orientation.first_frame", T::kInteger, "1", AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.orientation.last_frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.orientation.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
    {"task.angular_velocity", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Angular velocity over a range of frames, e.g. rolling."},
    {"task.angular_velocity.vector", T::kVector3, nullptr, Rate(), nullptr, "rad/s",
     "Target angular velocity (world frame)."},
    {"task.angular_velocity.first_frame", T::kInteger, "1", AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.angular_velocity.last_frame", T::kInteger, "-1", AtLeast(-1), nullptr, "", kFrameDoc},
    {"task.angular_velocity.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
    {"task.waypoints", T::kOptionalObject, nullptr, Any(), nullptr, "",
     "Centre of mass through points at given frames (navigation)."},
    {"task.waypoints.weight", T::kNumber, "1", Weight(), nullptr, "", kWeightDoc},
    {"task.waypoints.points", T::kObjectArray, nullptr, Any(), nullptr, "", "The waypoints."},
    {"task.waypoints.points[].point", T::kVector3, nullptr, Length(), nullptr, "m", "Waypoint."},
    {"task.waypoints.points[].frame", T::kInteger, nullptr, AtLeast(-1), nullptr, "", kFrameDoc},
  };
}

}  // namespace deformplan
