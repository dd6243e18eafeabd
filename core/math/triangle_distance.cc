#include "core/math/triangle_distance.h"

#include <algorithm>

#include <Eigen/Geometry>

namespace deformplan {
namespace {

TriangleClosestPoint Make(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b, const Eigen::Vector3d& c, double wa, double wb,
                          double wc) {
  TriangleClosestPoint r;
  r.barycentric = Eigen::Vector3d(wa, wb, wc);
  r.point = wa * a + wb * b + wc * c;
  r.squared_distance = (x - r.point).squaredNorm();
  return r;
}

}  // namespace

TriangleClosestPoint ClosestPointOnTriangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Dot products of the edge vectors with (x − corner) decide the region; each test below is the
  // sign of a barycentric coordinate of the projection of x (Ericson, Real-Time Collision
  // Detection, §5.1.5, derived independently here).
  const Eigen::Vector3d ab = b - a, ac = c - a, ax = x - a;
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0 && d2 <= 0) return Make(x, a, b, c, 1, 0, 0);

  const Eigen::Vector3d bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0 && d4 <= d3) return Make(x, a, b, c, 0, 1, 0);

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return Make(x, a, b, c, 1 - t, t, 0);
  }

  const Eigen::Vector3d cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0 && d5 <= d6) return Make(x, a, b, c, 0, 0, 1);

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return Make(x, a, b, c, 1 - t, 0, t);
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return Make(x, a, b, c, 0, 1 - t, t);
  }

  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // Zero area: every edge region test above was inconclusive; fall back to the edges.
    TriangleClosestPoint best = Make(x, a, b, c, 1, 0, 0);
    const Eigen::Vector3d* corners[3] = {&a, &b, &c};
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d& p = *corners[e];
      const Eigen::Vector3d& q = *corners[(e + 1) % 3];
      const double len2 = (q - p).squaredNorm();
      const double t = len2 > 0 ? std::clamp((x - p).dot(q - p) / len2, 0.0, 1.0) : 0.0;
      double w[3] = {0, 0, 0};
      w[e] = 1 - t;
      w[(e + 1) % 3] = t;
      const TriangleClosestPoint candidate = Make(x, a, b, c, w[0], w[1], w[2]);
      if (candidate.squared_distance < best.squared_distance) best = candidate;
    }
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  return Make(x, a, b, c, 1 - v - w, v, w);
}

}  // namespace deformplan
