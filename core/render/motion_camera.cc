#include "core/render/motion_camera.h"

#include <cmath>

#include <glog/logging.h>

namespace deformplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Which of ±v to keep: the one closer to `preferred`.
Eigen::Vector3d Orient(const Eigen::Vector3d& v, const Eigen::Vector3d& preferred) {
  return v.dot(preferred) < 0 ? -v : v;
}

// The component of v perpendicular to the unit vector n.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  return v - v.dot(n) * n;
}

}  // namespace

ViewFrame ChooseViewFrame(const std::optional<Eigen::Vector3d>& ground_normal,
                          const Eigen::Vector3d& gravity,
                          const std::optional<Eigen::Vector3d>& planar_normal,
                          const Eigen::Vector3d& travel) {
  // Looking from −y with +z up is the preferred view; from +z when the motion is in a
  // horizontal plane.
  const Eigen::Vector3d preferred_side = Eigen::Vector3d(0, -1, 1).normalized();
  ViewFrame frame;
  const std::optional<Eigen::Vector3d> plane =
      planar_normal ? std::optional<Eigen::Vector3d>(planar_normal->normalized()) : std::nullopt;
  if (ground_normal && ground_normal->norm() > 0) {
    frame.up = ground_normal->normalized();
  } else if (gravity.norm() > 0) {
    frame.up = -gravity.normalized();
  } else if (plane) {
    const Eigen::Vector3d across = plane->cross(travel);
    frame.up = Orient(across.norm() > 1e-9 * travel.norm() && travel.norm() > 0
                          ? across.normalized()
                          : plane->unitOrthogonal(),
                      Eigen::Vector3d(0, 1, 1));
  } else {
    frame.up = Eigen::Vector3d::UnitZ();
  }
  Eigen::Vector3d side;
  if (plane && Perpendicular(*plane, frame.up).norm() > 1e-6) {
    side = Perpendicular(*plane, frame.up).normalized();
  } else {
    const Eigen::Vector3d flat = Perpendicular(travel, frame.up);
    side = flat.norm() > 1e-9 ? frame.up.cross(flat).normalized()
                              : Perpendicular(preferred_side, frame.up);
    if (side.norm() < 1e-6) side = frame.up.unitOrthogonal();
    side.normalize();
  }
  frame.side = Orient(side, preferred_side);
  return frame;
}

bool ViewSettings::IsValid(std::string* why) const {
  if (!std::isfinite(azimuth_deg)) {
    *why = "azimuth is not finite";
    return false;
  }
  if (!(elevation_deg > -90 && elevation_deg < 90)) {
    *why = "elevation " + std::to_string(elevation_deg) + " deg is not in (-90, 90)";
    return false;
  }
  if (!(fov_y_deg > 0 && fov_y_deg < 180)) {
    *why = "field of view " + std::to_string(fov_y_deg) + " deg is not in (0, 180)";
    return false;
  }
  if (!(margin >= 1 && std::isfinite(margin))) {
    *why = "margin " + std::to_string(margin) + " is not a finite value >= 1";
    return false;
  }
  return true;
}

Camera MotionCamera(const Eigen::AlignedBox3d& box, const ViewFrame& frame,
                    const ViewSettings& settings, double aspect) {
  std::string why;
  CHECK(settings.IsValid(&why)) << why;
  const double elevation = settings.elevation_deg * kPi / 180;
  const Eigen::Vector3d raised =
      std::cos(elevation) * frame.side + std::sin(elevation) * frame.up;
  const Eigen::Vector3d from =
      Eigen::AngleAxisd(settings.azimuth_deg * kPi / 180, frame.up) * raised;
  return FrameBox(box, from, frame.up, settings.fov_y_deg, aspect, settings.margin);
}

}  // namespace deformplan
