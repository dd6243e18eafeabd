// A pinhole camera: rays through pixels, projection of points back to pixels, and the camera
// that frames a whole motion.
#ifndef DEFORMPLAN_CORE_RENDER_CAMERA_H_
#define DEFORMPLAN_CORE_RENDER_CAMERA_H_

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace deformplan {

struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(0, -3, 1);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // Not parallel to target − eye.
  double fov_y_deg = 40.0;                        // Vertical field of view, (0, 180).

  bool IsValid(std::string* why) const;
};

// A camera fixed to an image size: the orthonormal view basis and the pixel scale.
class CameraView {
 public:
  // CHECKs that `camera` is valid and the size positive.
  CameraView(const Camera& camera, int width, int height);

  const Eigen::Vector3d& eye() const { return eye_; }
  // The unit direction of the ray through the pixel coordinates (px, py), top-left origin, in
  // pixels (pixel centres at +0.5).
  Eigen::Vector3d RayDirection(double px, double py) const;
  // The pixel coordinates of `point` and its depth along the view axis; false when the point
  // is behind the eye (depth ≤ 0).
  bool Project(const Eigen::Vector3d& point, Eigen::Vector2d* pixel, double* depth) const;
  // The world size of one pixel at unit distance along the view axis.
  double pixel_angle() const { return 1.0 / focal_; }

 private:
  Eigen::Vector3d eye_, forward_, right_, down_;
  double focal_;  // Pixels per unit of tangent.
  double cx_, cy_;
};

// The camera that looks at the centre of `box` from direction `from` (pointing from the
// target toward the eye, any length) with image-up `up`, far enough that the box's bounding
// sphere fits in both the vertical and the horizontal field of view with `margin` (≥ 1) to
// spare. `aspect` = width / height. CHECKs that `from` is non-zero and not parallel to `up`.
Camera FrameBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& from,
                const Eigen::Vector3d& up, double fov_y_deg, double aspect, double margin);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_RENDER_CAMERA_H_
