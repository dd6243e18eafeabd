// A marker for option fields that have no default of their own: their value comes from a scene
// key, whose one default lives in the scene schema (core/scene/scene_schema.cc). A field left at
// kUnset fails its struct's IsValid check instead of silently using a second default.
#ifndef DEFORMPLAN_CORE_BASE_UNSET_H_
#define DEFORMPLAN_CORE_BASE_UNSET_H_

#include <limits>

namespace deformplan {

inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_UNSET_H_
