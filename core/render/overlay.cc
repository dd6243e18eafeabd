#include "core/render/overlay.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glog/logging.h>

namespace deformplan {
namespace {

// Surfaces within this fraction of a sample's depth in front of it do not hide it (a line
// drawn on a surface, an arrow starting at a contact point).
constexpr double kDepthTolerance = 0.01;

// Blends `style.color` into a disc of `radius` pixels at (x, y), sample depth `depth`.
void Stamp(double x, double y, double depth, double radius, const LineStyle& style,
           Framebuffer* frame) {
  const int x0 = std::max(0, static_cast<int>(std::floor(x - radius - 1)));
  const int x1 = std::min(frame->width - 1, static_cast<int>(std::ceil(x + radius + 1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(y - radius - 1)));
  const int y1 = std::min(frame->height - 1, static_cast<int>(std::ceil(y + radius + 1)));
  for (int py = y0; py <= y1; ++py) {
    for (int px = x0; px <= x1; ++px) {
      const double d = std::hypot(px + 0.5 - x, py + 0.5 - y);
      // One pixel of anti-aliased edge.
      const float coverage = static_cast<float>(std::clamp(radius + 0.5 - d, 0.0, 1.0));
      if (coverage <= 0) continue;
      const size_t k = static_cast<size_t>(py) * frame->width + px;
      const bool hidden = frame->depth[k] < depth * (1 - kDepthTolerance);
      const float alpha = coverage * (hidden ? style.hidden_opacity : 1.0f);
      frame->color[k] = (1 - alpha) * frame->color[k] + alpha * style.color;
    }
  }
}

// The segment sampled every half pixel on screen; parts behind the eye are skipped.
void DrawSegment(const CameraView& view, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 const LineStyle& style, Framebuffer* frame) {
  Eigen::Vector2d pa, pb;
  double da, db;
  if (!view.Project(a, &pa, &da) || !view.Project(b, &pb, &db)) return;
  const double length = (pb - pa).norm();
  // A segment reaching far off screen is not worth millions of samples.
  if (!(length < 1e5)) return;
  const int samples = std::max(1, static_cast<int>(std::ceil(2 * length)));
  for (int s = 0; s <= samples; ++s) {
    const double t = double(s) / samples;
    Eigen::Vector2d p;
    double depth;
    if (view.Project(a + t * (b - a), &p, &depth)) Stamp(p.x(), p.y(), depth, style.radius_px, style, frame);
  }
}

}  // namespace

Framebuffer::Framebuffer(int w, int h)
    : width(w), height(h), color(static_cast<size_t>(w) * h, Eigen::Vector3f::Zero()),
      depth(static_cast<size_t>(w) * h, std::numeric_limits<float>::infinity()) {}

void DrawPolyline(const CameraView& view, const Eigen::Matrix3Xd& points, const LineStyle& style,
                  Framebuffer* frame) {
  CHECK_GT(style.radius_px, 0);
  for (Eigen::Index k = 0; k + 1 < points.cols(); ++k)
    DrawSegment(view, points.col(k), points.col(k + 1), style, frame);
}

void DrawArrow(const CameraView& view, const Eigen::Vector3d& tail, const Eigen::Vector3d& head,
               const LineStyle& style, Framebuffer* frame) {
  CHECK_GT(style.radius_px, 0);
  DrawSegment(view, tail, head, style, frame);
  Eigen::Vector2d pt, ph;
  double dt, dh;
  if (!view.Project(tail, &pt, &dt) || !view.Project(head, &ph, &dh)) return;
  const Eigen::Vector2d back = pt - ph;
  const double length = back.norm();
  if (length < 1e-9) return;
  // Two strokes at ±25° from the shaft, a third of the arrow long (at most 10 pixels).
  const double stroke = std::min(10.0, length / 3);
  const double c = std::cos(0.436), s = std::sin(0.436);
  const Eigen::Vector2d u = back / length;
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector2d dir(c * u.x() - sign * s * u.y(), sign * s * u.x() + c * u.y());
    const int samples = static_cast<int>(std::ceil(2 * stroke));
    for (int k = 0; k <= samples; ++k) {
      const Eigen::Vector2d p = ph + (stroke * k / samples) * dir;
      Stamp(p.x(), p.y(), dh, style.radius_px, style, frame);
    }
  }
}

void DrawDot(const CameraView& view, const Eigen::Vector3d& point, const LineStyle& style,
             double radius_px, Framebuffer* frame) {
  CHECK_GT(radius_px, 0);
  Eigen::Vector2d p;
  double depth;
  if (view.Project(point, &p, &depth)) Stamp(p.x(), p.y(), depth, radius_px, style, frame);
}

}  // namespace deformplan
