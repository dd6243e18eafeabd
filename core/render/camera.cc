#include "core/render/camera.h"

#include <algorithm>
#include <cmath>

#include <glog/logging.h>

namespace deformplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

bool Camera::IsValid(std::string* why) const {
  if (!Finite(eye) || !Finite(target) || !Finite(up)) {
    *why = "camera eye, target and up must be finite";
    return false;
  }
  const Eigen::Vector3d forward = target - eye;
  if (forward.norm() <= 0) {
    *why = "camera eye and target coincide";
    return false;
  }
  if (up.norm() <= 0 || forward.normalized().cross(up.normalized()).norm() < 1e-6) {
    *why = "camera up is zero or parallel to the view direction";
    return false;
  }
  if (!(fov_y_deg > 0 && fov_y_deg < 180)) {
    *why = "camera field of view " + std::to_string(fov_y_deg) + " deg is not in (0, 180)";
    return false;
  }
  return true;
}

CameraView::CameraView(const Camera& camera, int width, int height) {
  std::string why;
  CHECK(camera.IsValid(&why)) << why;
  CHECK_GT(width, 0);
  CHECK_GT(height, 0);
  eye_ = camera.eye;
  forward_ = (camera.target - camera.eye).normalized();
  right_ = forward_.cross(camera.up).normalized();
  down_ = forward_.cross(right_);
  focal_ = 0.5 * height / std::tan(0.5 * camera.fov_y_deg * kPi / 180.0);
  cx_ = 0.5 * width;
  cy_ = 0.5 * height;
}

Eigen::Vector3d CameraView::RayDirection(double px, double py) const {
  return (forward_ + ((px - cx_) * right_ + (py - cy_) * down_) / focal_).normalized();
}

bool CameraView::Project(const Eigen::Vector3d& point, Eigen::Vector2d* pixel,
                         double* depth) const {
  const Eigen::Vector3d d = point - eye_;
  *depth = d.dot(forward_);
  if (*depth <= 0) return false;
  *pixel = Eigen::Vector2d(cx_ + focal_ * d.dot(right_) / *depth,
                           cy_ + focal_ * d.dot(down_) / *depth);
  return true;
}

Camera FrameBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& from,
                const Eigen::Vector3d& up, double fov_y_deg, double aspect, double margin) {
  CHECK_GT(from.norm(), 0);
  CHECK_GE(margin, 1.0);
  CHECK_GT(aspect, 0);
  CHECK_GT(from.normalized().cross(up.normalized()).norm(), 1e-6)
      << "the view direction is parallel to up";
  const double half_y = 0.5 * fov_y_deg * kPi / 180.0;
  const double half_x = std::atan(aspect * std::tan(half_y));
  // A flat or point-like box still needs a non-zero radius to stand back from.
  const double radius = std::max(0.5 * box.diagonal().norm(), 1e-3);
  const double distance = margin * radius / std::sin(std::min(half_x, half_y));
  Camera camera;
  camera.target = box.center();
  camera.eye = camera.target + distance * from.normalized();
  camera.up = up;
  camera.fov_y_deg = fov_y_deg;
  return camera;
}

}  // namespace deformplan
