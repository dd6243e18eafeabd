// The default view of a motion: which way is up, which side to look from, and the camera that
// frames every frame of it.
#ifndef DEFORMPLAN_CORE_RENDER_MOTION_CAMERA_H_
#define DEFORMPLAN_CORE_RENDER_MOTION_CAMERA_H_

#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/render/camera.h"

namespace deformplan {

// Unit world-up and the unit direction, perpendicular to it, from the motion toward the
// camera before elevation and azimuth.
struct ViewFrame {
  Eigen::Vector3d up;
  Eigen::Vector3d side;
};

// Up is the ground's normal, else −gravity, else (no gravity: a swimmer) a direction in the
// motion plane across the travel, else +z. The camera looks from the side perpendicular to the
// motion plane in planar mode, else perpendicular to the horizontal travel (from −y for travel
// along x), so that the motion crosses the image. Signs are chosen so that a planar normal
// along ±y gives a view from −y and one along ±z a view from +z. `travel` may be zero.
ViewFrame ChooseViewFrame(const std::optional<Eigen::Vector3d>& ground_normal,
                          const Eigen::Vector3d& gravity,
                          const std::optional<Eigen::Vector3d>& planar_normal,
                          const Eigen::Vector3d& travel);

struct ViewSettings {
  double azimuth_deg = 0;     // Turn of the view about up, degrees (positive: counter-clockwise seen from above).
  double elevation_deg = 20;  // Height of the eye above the side direction, degrees, (−90, 90).
  double fov_y_deg = 40;      // (0, 180).
  double margin = 1.05;       // ≥ 1: free space around the motion's bounding sphere.

  bool IsValid(std::string* why) const;
};

// The camera looking at the centre of `box` (every body position over the motion) from
// `frame.side` raised by the elevation and turned by the azimuth, far enough to see all of it
// (FrameBox). CHECKs that `settings` is valid.
Camera MotionCamera(const Eigen::AlignedBox3d& box, const ViewFrame& frame,
                    const ViewSettings& settings, double aspect);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_RENDER_MOTION_CAMERA_H_
