// Lines drawn over a ray-cast image: the centre-of-mass path and contact-force arrows. They
// are depth-tested against the surfaces, and drawn faded where a surface hides them (the
// centre of mass is inside the body), so that they stay readable.
#ifndef DEFORMPLAN_CORE_RENDER_OVERLAY_H_
#define DEFORMPLAN_CORE_RENDER_OVERLAY_H_

#include <vector>

#include <Eigen/Core>

#include "core/render/camera.h"

namespace deformplan {

// Linear colour and view-axis depth (+∞ where no surface is hit) per pixel, row-major.
struct Framebuffer {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> color;
  std::vector<float> depth;

  Framebuffer(int w, int h);
};

struct LineStyle {
  Eigen::Vector3f color = Eigen::Vector3f(0.1f, 0.2f, 0.8f);  // Linear RGB.
  double radius_px = 1.5;       // Half the line's width, pixels; > 0.
  float hidden_opacity = 0.35f;  // Opacity where a surface is in front, [0, 1].
};

// The polyline through the columns of `points` (3 × N, N ≥ 2; fewer draw nothing).
void DrawPolyline(const CameraView& view, const Eigen::Matrix3Xd& points, const LineStyle& style,
                  Framebuffer* frame);

// An arrow from `tail` to `head` with a head of two strokes at the head (screen space).
void DrawArrow(const CameraView& view, const Eigen::Vector3d& tail, const Eigen::Vector3d& head,
               const LineStyle& style, Framebuffer* frame);

// A filled disc of `radius_px` at `point` (e.g. the current frame's centre of mass).
void DrawDot(const CameraView& view, const Eigen::Vector3d& point, const LineStyle& style,
             double radius_px, Framebuffer* frame);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_RENDER_OVERLAY_H_
