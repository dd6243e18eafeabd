#include "core/mesh/fish_surface.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace deformplan {
namespace {

// NACA 00xx half-thickness polynomial over unit chord, shifted by its trailing-edge value
// N(1) = 0.0021 so it vanishes at both ends.
double NacaThickness(double t) {
  const double n = 0.2969 * std::sqrt(t) - 0.1260 * t - 0.3516 * t * t + 0.2843 * t * t * t -
                   0.1015 * t * t * t * t;
  constexpr double kTrailingEdge = 0.2969 - 0.1260 - 0.3516 + 0.2843 - 0.1015;
  return n - kTrailingEdge * t;
}

// The maximum of NacaThickness (≈ 0.0994 at t ≈ 0.30), sampled: it only fixes the profile's
// scale, so 1e-3 steps in t are plenty.
double NacaThicknessMax() {
  double best = 0.0;
  for (int k = 1; k < 1000; ++k) best = std::max(best, NacaThickness(k / 1000.0));
  return best;
}

// Half-height and half-width of the cross-section at s ∈ [0, 1] (see the header).
Eigen::Vector2d SemiAxes(const FishSurfaceOptions& o, double s, double naca_max) {
  const double p = o.peduncle_ratio;
  if (s <= o.tail_start) {
    const double t = s / o.tail_start;
    const double e = (1.0 - p * t) * NacaThickness(t) / naca_max + p * t;
    return {0.5 * o.body_height * e, 0.5 * o.body_width * e};
  }
  const double tau = (s - o.tail_start) / (1.0 - o.tail_start);
  const double sigma = tau * tau * (3.0 - 2.0 * tau);
  const double root_height = 0.5 * o.body_height * p, root_width = 0.5 * o.body_width * p;
  return {root_height + sigma * (0.5 * o.fin_height - root_height),
          root_width + sigma * (0.5 * o.fin_thickness - root_width)};
}

}  // namespace

bool FishSurfaceOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& field, const std::string& rule, double value) {
    if (why != nullptr) {
      std::ostringstream s;
      s << "FishSurfaceOptions." << field << " must be " << rule << ", got " << value;
      *why = s.str();
    }
    return false;
  };
  const std::pair<const char*, double> sizes[] = {{"length", length},
                                                  {"body_height", body_height},
                                                  {"body_width", body_width},
                                                  {"fin_height", fin_height},
                                                  {"fin_thickness", fin_thickness}};
  for (const auto& [name, value] : sizes)
    if (!(value > 0 && std::isfinite(value))) return fail(name, "positive and finite", value);
  if (!(tail_start > 0 && tail_start < 1)) return fail("tail_start", "in (0, 1)", tail_start);
  if (!(peduncle_ratio > 0 && peduncle_ratio < 1))
    return fail("peduncle_ratio", "in (0, 1)", peduncle_ratio);
  if (rings < 2) return fail("rings", ">= 2", rings);
  if (segments < 3) return fail("segments", ">= 3", segments);
  // Vertex and triangle indices are int: bounded far below overflow (2 rings x segments
  // triangles), and below what a body could ever be tetrahedralized from.
  if (rings > kMaxFishRings) return fail("rings", "<= " + std::to_string(kMaxFishRings), rings);
  if (segments > kMaxFishRings)
    return fail("segments", "<= " + std::to_string(kMaxFishRings), segments);
  return true;
}

StatusOr<SurfaceMesh> MakeFishSurface(const FishSurfaceOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  const int rings = options.rings, segments = options.segments;
  const double naca_max = NacaThicknessMax();
  SurfaceMesh mesh;
  // Vertex 0 the nose apex, then ring i ∈ [0, rings) vertex j at 1 + i·segments + j, last the
  // fin centre.
  mesh.vertices.resize(3, rings * segments + 2);
  mesh.vertices.col(0).setZero();
  for (int i = 0; i < rings; ++i) {
    // Cosine spacing over the open interval (0, 1]: s_i = ½ (1 − cos(π (i + 1) / rings)).
    const double s = 0.5 * (1.0 - std::cos(M_PI * (i + 1) / rings));
    const Eigen::Vector2d axes = SemiAxes(options, s, naca_max);
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * M_PI * j / segments;
      mesh.vertices.col(1 + i * segments + j) << options.length * s, axes.y() * std::cos(phi),
          axes.x() * std::sin(phi);
    }
  }
  const int centre = rings * segments + 1;
  mesh.vertices.col(centre) << options.length, 0.0, 0.0;

  // φ increases counter-clockwise about +x, so for ring vertices a = (i, j), b = (i, j + 1)
  // and their successors c = (i + 1, j + 1), d = (i + 1, j), (a, b, c) and (a, c, d) face out.
  mesh.triangles.resize(3, 2 * rings * segments);
  int f = 0;
  auto vertex = [segments](int i, int j) { return 1 + i * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) mesh.triangles.col(f++) << 0, vertex(0, j + 1), vertex(0, j);
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.col(f++) << vertex(i, j), vertex(i, j + 1), vertex(i + 1, j + 1);
      mesh.triangles.col(f++) << vertex(i, j), vertex(i + 1, j + 1), vertex(i + 1, j);
    }
  }
  for (int j = 0; j < segments; ++j)
    mesh.triangles.col(f++) << centre, vertex(rings - 1, j), vertex(rings - 1, j + 1);
  return mesh;
}

}  // namespace deformplan
