#include "tumble/collision/ray_cast.h"

#include "shapes/shape_dispatch.h"
#include "tumble/internal/validation.h"

namespace tumble::collision {

std::optional<ShapeRayHit> rayCast(const Shape& shape, const Pose& pose, const Vec3& origin,
                                   const Vec3& direction, double maxDistance) {
  validate(shape, "shape");
  const Pose checked = detail::checkedPose(pose, "pose");
  detail::requireFinite(origin, "origin");
  detail::requireFinite(direction, "direction");
  detail::requireNonNegative(maxDistance, "max_distance");
  const double length = direction.norm();
  if (!(length > 0.0)) {
    detail::requirePositive(length, "|direction|");
  }
  const Vec3 unit = direction / length;
  const Vec3 o = checked.inverseTransformPoint(origin);
  const Vec3 d = checked.orientation.conjugate() * unit;
  const detail::LocalRayHit local = detail::localRayCast(shape, o, d);
  ShapeRayHit hit;
  if (local.inside) {
    hit.startedInside = true;
    hit.point = origin;
    hit.normal = -unit;
    return hit;
  }
  if (!(local.t <= maxDistance)) {
    return std::nullopt;
  }
  hit.distance = local.t;
  hit.point = origin + local.t * unit;
  hit.normal = checked.orientation * local.normal;
  return hit;
}

}  // namespace tumble::collision
