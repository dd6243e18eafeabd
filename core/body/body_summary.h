// What deformplan_precompute tells the user about a body: a human-readable summary and the
// same facts as JSON (--summary_json), from a PrecomputeReport.
#ifndef DEFORMPLAN_CORE_BODY_BODY_SUMMARY_H_
#define DEFORMPLAN_CORE_BODY_BODY_SUMMARY_H_

#include <string>

#include "core/body/precompute.h"

namespace deformplan {

// Lines of "label: value": mesh sizes, volume and mass, surface report, frequencies in Hz,
// cubature sets, per-stage wall and CPU seconds.
std::string PrecomputeSummaryText(const PrecomputeReport& report);

// A JSON object (2-space indented) with the keys
//   vertices, tets, volume_m3, mass_kg, surface_closed, frequencies_hz (ascending, rigid
//   modes excluded), rigid_modes, extended_basis_columns, tet_method,
//   surface {vertices, triangles, edges, boundary_edges, nonmanifold_edges,
//            misoriented_edges, components, closed, signed_volume_m3 (closed only),
//            bbox_min, bbox_max},
//   tet_mesh {min_volume_m3, max_volume_m3, min_quality, max_quality, components},
//   voxel {voxel_size_m, cells, kept_cells, surface_cells, bridge_cells} (voxel path only),
//   embedding {outside_vertices, max_distance_m},
//   cubature {<set> {items, selected, fraction, train_error, heldout_error,
//                    reached_tolerance, method, seconds}},
//   timings_s {<stage>: wall seconds}, cpu_s {<stage>: CPU seconds}.
// NaN values (no held-out samples) are written as null.
std::string PrecomputeSummaryJson(const PrecomputeReport& report);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BODY_BODY_SUMMARY_H_
