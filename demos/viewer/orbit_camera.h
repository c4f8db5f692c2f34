#pragma once
// A camera that orbits a target point: yaw and pitch about it, a distance from it, and a
// vertical field of view. It turns pixels into rays (for picking) and points into pixels.
// Pixel coordinates have their origin at the top-left corner, y down, as the cursor's do.

#include <optional>

#include <Eigen/Core>

#include "tumble/math.h"

namespace tumble {
class World;
}

namespace tumble::viewer {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = -Vec3::UnitZ();  ///< unit
};

class OrbitCamera {
public:
  /// Looks at the dynamic bodies (all bodies if none is dynamic), and at the parts of static
  /// bodies near them, from the front and a little above, far enough back that they fit.
  void frame(const World& world, double aspect);

  void orbit(double dxPixels, double dyPixels);
  void pan(double dxPixels, double dyPixels, int viewportHeight);
  void zoom(double wheelSteps);

  Vec3 eye() const;
  Vec3 forward() const;  ///< unit, from the eye towards the target
  Vec3 right() const;    ///< unit
  Vec3 up() const;       ///< unit, the view's up
  const Vec3& target() const { return target_; }
  double distance() const { return distance_; }

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;

  /// The ray from the eye through pixel (x, y) of a width x height viewport.
  Ray rayThroughPixel(double x, double y, int width, int height) const;
  /// Where `point` lands in the viewport, or nothing when it is behind the eye.
  std::optional<Eigen::Vector2d> project(const Vec3& point, int width, int height) const;

private:
  Vec3 target_ = Vec3(0.0, 1.0, 0.0);
  double yaw_ = 0.0;        ///< rad about +y; 0 looks along -z
  double pitch_ = 0.35;     ///< rad above the horizon
  double distance_ = 12.0;  ///< m
  double fovY_ = 0.785398;  ///< rad, 45 degrees
};

}  // namespace tumble::viewer
