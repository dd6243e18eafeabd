// Closed test surfaces and brute-force geometry references shared by the core tests and the
// environment benchmark. The references use other algorithms than the code under test.
#ifndef DEFORMPLAN_TEST_CORE_TEST_MESHES_H_
#define DEFORMPLAN_TEST_CORE_TEST_MESHES_H_

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/mesh/surface_mesh.h"

namespace deformplan {
namespace testing_meshes {

// A closed, outward-oriented star-shaped surface: a latitude/longitude sphere of `slices` ×
// `stacks` cells whose radius varies smoothly in [0.7, 1.3] · radius (random phase from rng).
// Triangle count: 2 · slices · (stacks − 1).
inline SurfaceMesh MakeLumpySphere(int slices, int stacks, double radius, std::mt19937* rng) {
  std::uniform_real_distribution<double> phase(0, 2 * M_PI);
  const double p1 = phase(*rng), p2 = phase(*rng);
  auto r = [&](double theta, double phi) {
    return radius * (1 + 0.2 * std::sin(3 * phi + p1) * std::sin(2 * theta) +
                     0.1 * std::cos(2 * theta + p2));
  };
  SurfaceMesh m;
  m.vertices.resize(3, 2 + slices * (stacks - 1));
  m.vertices.col(0) = Eigen::Vector3d(0, 0, r(0, 0));
  for (int s = 1; s < stacks; ++s) {
    const double theta = M_PI * s / stacks;
    for (int l = 0; l < slices; ++l) {
      const double phi = 2 * M_PI * l / slices;
      m.vertices.col(1 + (s - 1) * slices + l) =
          r(theta, phi) * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                          std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  const int south = 1 + slices * (stacks - 1);
  m.vertices.col(south) = Eigen::Vector3d(0, 0, -r(M_PI, 0));
  auto ring = [&](int s, int l) { return 1 + (s - 1) * slices + (l % slices); };
  m.triangles.resize(3, 2 * slices * (stacks - 1));
  int t = 0;
  for (int l = 0; l < slices; ++l) {
    m.triangles.col(t++) = Eigen::Vector3i(0, ring(1, l), ring(1, l + 1));
    m.triangles.col(t++) = Eigen::Vector3i(south, ring(stacks - 1, l + 1), ring(stacks - 1, l));
  }
  for (int s = 1; s + 1 < stacks; ++s) {
    for (int l = 0; l < slices; ++l) {
      m.triangles.col(t++) = Eigen::Vector3i(ring(s, l), ring(s + 1, l), ring(s + 1, l + 1));
      m.triangles.col(t++) = Eigen::Vector3i(ring(s, l), ring(s + 1, l + 1), ring(s, l + 1));
    }
  }
  return m;
}

// The axis-aligned box [lo, hi], 12 outward triangles.
inline SurfaceMesh MakeBoxSurface(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  SurfaceMesh m;
  m.vertices.resize(3, 8);
  for (int k = 0; k < 8; ++k) {
    m.vertices.col(k) = Eigen::Vector3d(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                        k & 4 ? hi.z() : lo.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  m.triangles.resize(3, 12);
  m.triangles << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 7, 6, 4, 6, 3, 7,             //
      3, 1, 7, 6, 5, 4, 3, 7, 6, 2, 7, 5;
  return m;
}

// Squared distance from x to triangle (a, b, c): the plane projection when it falls inside the
// triangle, else the nearest of the three edges (not the Voronoi-region code under test).
inline double BruteTriangleSquaredDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0) {
    const Eigen::Vector3d p = x - n.dot(x - a) / n.squaredNorm() * n;
    const double wa = n.dot((c - b).cross(p - b)), wb = n.dot((a - c).cross(p - c)),
                 wc = n.dot((b - a).cross(p - a));
    if (wa >= 0 && wb >= 0 && wc >= 0) return (x - p).squaredNorm();
  }
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d* v[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector3d d = *v[(e + 1) % 3] - *v[e];
    const double t = std::clamp(d.squaredNorm() > 0 ? (x - *v[e]).dot(d) / d.squaredNorm() : 0.0,
                                0.0, 1.0);
    best = std::min(best, (x - *v[e] - t * d).squaredNorm());
  }
  return best;
}

inline double BruteMeshDistance(const Eigen::Vector3d& x, const SurfaceMesh& m) {
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < m.num_triangles(); ++t) {
    best = std::min(best, BruteTriangleSquaredDistance(x, m.vertices.col(m.triangles(0, t)),
                                                       m.vertices.col(m.triangles(1, t)),
                                                       m.vertices.col(m.triangles(2, t))));
  }
  return std::sqrt(best);
}

// Generalized winding number: Σ signed solid angles / 4π (≈ 1 inside a closed outward mesh,
// ≈ 0 outside), an inside test independent of ray casting.
inline double WindingNumber(const Eigen::Vector3d& x, const SurfaceMesh& m) {
  double total = 0;
  for (int t = 0; t < m.num_triangles(); ++t) {
    const Eigen::Vector3d a = m.vertices.col(m.triangles(0, t)) - x;
    const Eigen::Vector3d b = m.vertices.col(m.triangles(1, t)) - x;
    const Eigen::Vector3d c = m.vertices.col(m.triangles(2, t)) - x;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2 * std::atan2(a.dot(b.cross(c)),
                            la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total / (4 * M_PI);
}

// Reads the v/f lines of a triangle OBJ (1-based indices, no slashes).
inline SurfaceMesh ReadTriangleObj(const std::string& path) {
  std::ifstream file(path);
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      in >> p.x() >> p.y() >> p.z();
      v.push_back(p);
    } else if (tag == "f") {
      Eigen::Vector3i t;
      in >> t.x() >> t.y() >> t.z();
      f.push_back(t.array() - 1);
    }
  }
  SurfaceMesh m;
  m.vertices.resize(3, v.size());
  m.triangles.resize(3, f.size());
  for (size_t k = 0; k < v.size(); ++k) m.vertices.col(k) = v[k];
  for (size_t k = 0; k < f.size(); ++k) m.triangles.col(k) = f[k];
  return m;
}

}  // namespace testing_meshes
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_CORE_TEST_MESHES_H_
