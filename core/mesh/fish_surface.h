// A fish-like closed surface of our own, for swimming scenes and the drag cubature: a body of
// revolution along x whose cross-sections are ellipses (half-height a(s) along z, half-width
// b(s) along y, s = x / length ∈ [0, 1]), ending in a flattened tail fin.
//
//   body, s ∈ [0, s_t]:  a = body_height/2 · e(t), b = body_width/2 · e(t), t = s / s_t, with
//                        e(t) = (1 − p t) N(t) / N_max + p t, N the NACA 00xx thickness
//                        polynomial (round nose, tapering back), p = peduncle_ratio;
//   tail, s ∈ [s_t, 1]:  τ = (s − s_t) / (1 − s_t), σ(τ) = 3τ² − 2τ³;
//                        a grows from the peduncle's to fin_height/2, b shrinks from the
//                        peduncle's to fin_thickness/2, both by σ.
// The nose is one apex vertex, the fin's trailing edge a fan around one centre vertex. Rings
// are spaced by cosine spacing (dense at both ends, where the profile turns fastest).
// Triangles wind counter-clockwise seen from outside; the surface is closed, manifold and free
// of self-intersections (cross-sections lie in distinct planes x = const and are star-shaped
// around the x axis), so TetGen accepts it.
#ifndef DEFORMPLAN_CORE_MESH_FISH_SURFACE_H_
#define DEFORMPLAN_CORE_MESH_FISH_SURFACE_H_

#include <string>

#include "core/base/status.h"
#include "core/mesh/surface_mesh.h"

namespace deformplan {

// The upper bound of FishSurfaceOptions' rings and segments (2 × 4096² triangles at most).
inline constexpr int kMaxFishRings = 4096;

struct FishSurfaceOptions {
  double length = 0.6;  // Nose to fin edge along x, m; > 0.
  // Largest body extents, m; > 0 (max e(t) = 1 to 0.1% for the default p, so they are met
  // to that accuracy; the fin may be taller than the body).
  double body_height = 0.14;     // Along z.
  double body_width = 0.07;      // Along y.
  double tail_start = 0.78;      // s_t: fraction of the length where the tail begins; (0, 1).
  double peduncle_ratio = 0.2;   // p: tail-root size over the largest body size; (0, 1).
  double fin_height = 0.16;      // Fin extent along z at its trailing edge, m; > 0.
  double fin_thickness = 0.006;  // Fin extent along y at its trailing edge, m; > 0.
  int rings = 48;                // Cross-sections between nose apex and fin centre; in [2, 4096].
  int segments = 24;             // Vertices per cross-section; in [3, 4096].

  bool IsValid(std::string* why) const;
};

// The fish surface, nose at x = 0, fin edge at x = length, centred on the x axis.
// rings · segments + 2 vertices, 2 · rings · segments triangles. Error on invalid options.
StatusOr<SurfaceMesh> MakeFishSurface(const FishSurfaceOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_MESH_FISH_SURFACE_H_
