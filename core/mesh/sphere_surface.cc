#include "core/mesh/sphere_surface.h"

#include <cmath>
#include <sstream>

namespace deformplan {

bool SphereSurfaceOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& field, const std::string& rule, double value) {
    if (why != nullptr) {
      std::ostringstream s;
      s << "SphereSurfaceOptions." << field << " must be " << rule << ", got " << value;
      *why = s.str();
    }
    return false;
  };
  if (!(radius > 0 && std::isfinite(radius))) return fail("radius", "positive and finite", radius);
  if (rings < 1) return fail("rings", ">= 1", rings);
  if (segments < 3) return fail("segments", ">= 3", segments);
  if (rings > kMaxSphereRings) return fail("rings", "<= " + std::to_string(kMaxSphereRings), rings);
  if (segments > kMaxSphereRings)
    return fail("segments", "<= " + std::to_string(kMaxSphereRings), segments);
  return true;
}

StatusOr<SurfaceMesh> MakeSphereSurface(const SphereSurfaceOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::Error(why);
  const int rings = options.rings, segments = options.segments;
  const double r = options.radius;
  SurfaceMesh mesh;
  // Vertex 0 the north pole (+z), ring i ∈ [0, rings) vertex j at 1 + i·segments + j (polar
  // angle π (i + 1) / (rings + 1), azimuth 2π j / segments), last the south pole.
  mesh.vertices.resize(3, rings * segments + 2);
  mesh.vertices.col(0) << 0.0, 0.0, r;
  for (int i = 0; i < rings; ++i) {
    const double polar = M_PI * (i + 1) / (rings + 1);
    for (int j = 0; j < segments; ++j) {
      const double azimuth = 2.0 * M_PI * j / segments;
      mesh.vertices.col(1 + i * segments + j) << r * std::sin(polar) * std::cos(azimuth),
          r * std::sin(polar) * std::sin(azimuth), r * std::cos(polar);
    }
  }
  const int south = rings * segments + 1;
  mesh.vertices.col(south) << 0.0, 0.0, -r;

  // The azimuth turns counter-clockwise about +z and the rings run north to south, so for
  // a = (i, j), b = (i, j + 1), c = (i + 1, j + 1), d = (i + 1, j) the triangles (a, d, c) and
  // (a, c, b) face out, as do the caps (north, a, b) and (south, d, c).
  mesh.triangles.resize(3, 2 * rings * segments);
  int f = 0;
  auto vertex = [segments](int i, int j) { return 1 + i * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) mesh.triangles.col(f++) << 0, vertex(0, j), vertex(0, j + 1);
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      mesh.triangles.col(f++) << vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1);
      mesh.triangles.col(f++) << vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1);
    }
  }
  for (int j = 0; j < segments; ++j)
    mesh.triangles.col(f++) << south, vertex(rings - 1, j + 1), vertex(rings - 1, j);
  return mesh;
}

}  // namespace deformplan
