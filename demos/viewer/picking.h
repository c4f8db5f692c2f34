#pragma once
// Mouse interaction with bodies through World::rayCast.
//
// A click pushes: the force F = clickForce * d along the unit ray direction d acts at the hit
// point p for one step, through World::addForceAtPosition, so the body gains momentum F dt and
// angular momentum (p - x_com) x F dt: hit off-centre, it spins about that axis.
// A right-drag grabs: a damped spring pulls the grabbed material point towards where the cursor
// meets a plane facing the camera through the original hit point.

#include <optional>

#include "debug_lines.h"
#include "orbit_camera.h"
#include "tumble/body_id.h"
#include "tumble/math.h"

namespace tumble {
class World;
}

namespace tumble::viewer {

/// How far a pick ray reaches, m.
inline constexpr double kPickDistance = 1000.0;

struct Push {
  BodyId body;
  Vec3 point = Vec3::Zero();        ///< m, world, where the ray hit
  Vec3 centre = Vec3::Zero();       ///< m, the body's centre of mass when it was hit
  Vec3 direction = Vec3::Zero();    ///< unit, the ray's
  Vec3 force = Vec3::Zero();        ///< N, applied at `point` during the next step
  Vec3 omegaBefore = Vec3::Zero();  ///< rad/s, before that step
};

/// Casts `ray`; on a dynamic body, adds the push force for the next step and says what it did.
std::optional<Push> pushBody(World& world, const Ray& ray, double clickForce);

class SpringGrab {
public:
  /// Grabs the dynamic body under `ray`, if any; `viewDirection` orients the drag plane.
  bool begin(const World& world, const Ray& ray, const Vec3& viewDirection);
  /// Moves the spring's far end to where `ray` meets the drag plane.
  void aim(const Ray& ray);
  /// Adds the spring and damper force for the coming step. Lets go if the body is gone.
  void apply(World& world);
  void end() { body_.reset(); }
  bool active() const { return body_.has_value(); }
  /// The spring as a line from the grabbed point to the cursor's point.
  void draw(const World& world, DebugLines& lines) const;

private:
  std::optional<BodyId> body_;
  Vec3 localAnchor_ = Vec3::Zero();  ///< m, body frame, relative to the centre of mass
  Vec3 planePoint_ = Vec3::Zero();
  Vec3 planeNormal_ = Vec3::UnitZ();
  Vec3 target_ = Vec3::Zero();
};

}  // namespace tumble::viewer
