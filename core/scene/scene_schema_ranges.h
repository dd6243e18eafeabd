// The ranges the scene schema's sections give their keys (scene_schema_sections.h), named by
// what they bound so that one kind of quantity has one range everywhere. In their own
// namespace: the short names are for the schema's tables only.
#ifndef DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_RANGES_H_
#define DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_RANGES_H_

#include <limits>

#include "core/scene/scene_schema.h"

namespace deformplan::schema_range {

inline SchemaRange Any() { return SchemaRange(); }
inline SchemaRange AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
inline SchemaRange Closed(double lo, double hi) { return {lo, hi, false, false}; }
inline SchemaRange Open(double lo, double hi) { return {lo, hi, true, true}; }
inline SchemaRange OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
// Physical magnitudes get finite ranges, wide for any real scene yet narrow enough that every
// derived quantity (masses, h^-2, squared residuals, stiffness times h^2) stays inside double
// range: a time step of 1e-300 or a gravity of 1e300 is a key's error, not a crash later.
inline SchemaRange Length() { return Closed(-1e4, 1e4); }         // m: positions, heights.
inline SchemaRange Angle() { return Closed(-1e3, 1e3); }          // rad: rotation vectors.
inline SchemaRange Rate() { return Closed(-1e3, 1e3); }           // m/s, rad/s, m/s^2.
inline SchemaRange Scale() { return Closed(1e-4, 1e4); }          // Scale factors.
inline SchemaRange Weight() { return Closed(0, 1e8); }            // Objective weights.
inline SchemaRange Distance() { return OpenClosed(0, 1e3); }      // m, > 0: thresholds.

}  // namespace deformplan::schema_range

#endif  // DEFORMPLAN_CORE_SCENE_SCENE_SCHEMA_RANGES_H_
