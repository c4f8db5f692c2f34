#pragma once
// Exact ray casts against single shapes.

#include <optional>

#include "tumble/collision/shape.h"

namespace tumble::collision {

/// Where a ray first meets one shape.
struct ShapeRayHit {
  double distance = 0.0;        ///< m along the unit direction; 0 when the ray starts inside
  Vec3 point = Vec3::Zero();    ///< m, world
  Vec3 normal = Vec3::UnitY();  ///< unit, world, the outward surface normal (-direction inside)
  bool startedInside = false;   ///< the origin lies inside the shape (then distance is 0)
};

/// The first hit of `origin + t * direction`, t in [0, maxDistance], on `shape` at `pose`.
/// `direction` need not be unit length but must be finite and non-zero.
std::optional<ShapeRayHit> rayCast(const Shape& shape, const Pose& pose, const Vec3& origin,
                                   const Vec3& direction, double maxDistance);

}  // namespace tumble::collision
