// Procedural test surfaces for the tetrahedralizers, with their exact volumes and areas.
#ifndef DEFORMPLAN_TEST_CORE_PROCEDURAL_SURFACES_H_
#define DEFORMPLAN_TEST_CORE_PROCEDURAL_SURFACES_H_

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "core/mesh/surface_mesh.h"

namespace deformplan {
namespace testing_util {

// Axis-aligned box [lo, hi], 8 vertices and 12 outward (counter-clockwise) triangles.
inline SurfaceMesh MakeBoxSurface(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  SurfaceMesh box;
  box.vertices.resize(3, 8);
  for (int c = 0; c < 8; ++c)
    box.vertices.col(c) << (c & 1 ? hi : lo).x(), (c & 2 ? hi : lo).y(), (c & 4 ? hi : lo).z();
  box.triangles.resize(3, 12);
  box.triangles << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 7, 6, 4, 6, 3, 7,               //
      3, 1, 7, 6, 5, 4, 3, 7, 6, 2, 7, 5;
  return box;
}

// The box without its two top (z = hi.z) triangles: open, 4 boundary edges.
inline SurfaceMesh MakeOpenBoxSurface(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  SurfaceMesh box = MakeBoxSurface(lo, hi);
  Eigen::Matrix3Xi kept(3, 10);
  int n = 0;
  for (int f = 0; f < 12; ++f) {
    bool top = true;
    for (int c = 0; c < 3; ++c) top = top && (box.triangles(c, f) & 4);
    if (!top) kept.col(n++) = box.triangles.col(f);
  }
  box.triangles = kept;
  return box;
}

// UV sphere: `rings` latitude bands, `segments` longitudes, poles on the z axis, outward.
inline SurfaceMesh MakeUvSphere(const Eigen::Vector3d& center, double radius, int rings,
                                int segments) {
  SurfaceMesh s;
  const int n = 2 + (rings - 1) * segments;
  s.vertices.resize(3, n);
  s.vertices.col(0) = center + Eigen::Vector3d(0, 0, -radius);
  s.vertices.col(n - 1) = center + Eigen::Vector3d(0, 0, radius);
  for (int r = 1; r < rings; ++r) {
    const double theta = M_PI * r / rings - M_PI / 2;
    for (int k = 0; k < segments; ++k) {
      const double phi = 2 * M_PI * k / segments;
      s.vertices.col(1 + (r - 1) * segments + k) =
          center + radius * Eigen::Vector3d(std::cos(theta) * std::cos(phi),
                                            std::cos(theta) * std::sin(phi), std::sin(theta));
    }
  }
  const auto ring_vertex = [&](int r, int k) { return 1 + (r - 1) * segments + k % segments; };
  std::vector<Eigen::Vector3i> faces;
  for (int k = 0; k < segments; ++k) {
    faces.emplace_back(0, ring_vertex(1, k + 1), ring_vertex(1, k));
    faces.emplace_back(n - 1, ring_vertex(rings - 1, k), ring_vertex(rings - 1, k + 1));
    for (int r = 1; r + 1 < rings; ++r) {
      faces.emplace_back(ring_vertex(r, k), ring_vertex(r, k + 1), ring_vertex(r + 1, k + 1));
      faces.emplace_back(ring_vertex(r, k), ring_vertex(r + 1, k + 1), ring_vertex(r + 1, k));
    }
  }
  s.triangles.resize(3, faces.size());
  for (size_t f = 0; f < faces.size(); ++f) s.triangles.col(f) = faces[f];
  return s;
}

// Both meshes in one, without welding: two overlapping parts make a self-intersecting surface,
// two apart a multi-part one.
inline SurfaceMesh Concatenate(const SurfaceMesh& a, const SurfaceMesh& b) {
  SurfaceMesh c;
  c.vertices.resize(3, a.num_vertices() + b.num_vertices());
  c.vertices << a.vertices, b.vertices;
  c.triangles.resize(3, a.num_triangles() + b.num_triangles());
  c.triangles << a.triangles, (b.triangles.array() + a.num_vertices()).matrix();
  return c;
}

// Enclosed volume by the divergence theorem (exact for the polyhedron).
inline double SurfaceVolume(const SurfaceMesh& s) {
  double v = 0;
  for (int f = 0; f < s.num_triangles(); ++f)
    v += s.vertices.col(s.triangles(0, f))
             .dot(s.vertices.col(s.triangles(1, f)).cross(s.vertices.col(s.triangles(2, f))));
  return v / 6.0;
}

// Volume of the outer parallel shell of width eps around an a × b × c box (Steiner):
// A eps + π (a + b + c) eps² + (4/3) π eps³, A the box's area. Bounds what a voxelization
// with cell diagonal eps adds to the box.
inline double BoxShellVolume(const Eigen::Vector3d& size, double eps) {
  const double area = 2 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
  return area * eps + M_PI * size.sum() * eps * eps + 4.0 / 3.0 * M_PI * std::pow(eps, 3);
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_CORE_PROCEDURAL_SURFACES_H_
