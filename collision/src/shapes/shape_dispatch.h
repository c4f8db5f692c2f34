#pragma once
// Every shape's file, and each per-shape query on a Shape through the one visitor. A new shape's
// file is included here; each query below then reaches it.

#include "box_shape.h"
#include "cone_shape.h"
#include "shape_kind.h"
#include "sphere_shape.h"

namespace tumble::collision::detail {

/// The feature of `shape` at `pose` furthest along the unit world `direction`.
inline Feature supportFeature(const Shape& shape, const Pose& pose, const Vec3& direction) {
  return visitShape(shape, [&](const auto& s) {
    return KindOf<decltype(s)>::supportFeature(s, pose, direction);
  });
}

/// The support function: max over the shape at `pose` of direction . x, world.
inline double supportDistance(const Shape& shape, const Pose& pose, const Vec3& direction) {
  const Vec3 local = pose.orientation.conjugate() * direction;
  const double reach =
      visitShape(shape, [&](const auto& s) { return KindOf<decltype(s)>::supportReach(s, local); });
  return direction.dot(pose.position) + reach;
}

/// The world directions of the shape's flat faces (a box's three axes, a cone's axis; none for a
/// sphere), written to `out`; returns how many.
inline std::size_t faceDirections(const Shape& shape, const Pose& pose, std::array<Vec3, 3>& out) {
  return visitShape(shape, [&](const auto& s) {
    return KindOf<decltype(s)>::faceDirections(s, pose, out);
  });
}

/// Whether FCL's normal for a pair with this shape is only a start (see normal_refinement.h).
inline bool needsNormalPolish(const Shape& shape) {
  return visitShape(shape, [](const auto& s) { return KindOf<decltype(s)>::kPolishNormal; });
}

/// What the separation bound stands a shape in by.
struct BoundingVolume {
  Vec3 halfExtents;  ///< m, the box about the frame's origin that holds the shape
  bool isBall;       ///< the shape is the ball of radius halfExtents.x()
};

inline BoundingVolume boundingVolume(const Shape& shape) {
  return visitShape(shape, [](const auto& s) {
    using Kind = KindOf<decltype(s)>;
    return BoundingVolume{Kind::boundingHalfExtents(s), Kind::kIsBall};
  });
}

/// m: the farthest point of the shape from its frame's origin.
inline double shapeReach(const Shape& shape) {
  return visitShape(shape, [](const auto& s) { return KindOf<decltype(s)>::reach(s); });
}

/// m: the shape's least radius, half extent or half height.
inline double shapeSize(const Shape& shape) {
  return visitShape(shape, [](const auto& s) { return KindOf<decltype(s)>::size(s); });
}

/// The first hit of `o + t * d` (d unit) on the shape, all in the shape's frame.
inline LocalRayHit localRayCast(const Shape& shape, const Vec3& o, const Vec3& d) {
  return visitShape(shape, [&](const auto& s) { return KindOf<decltype(s)>::rayCast(s, o, d); });
}

/// The FCL primitive the shape is built as.
inline FclGeometryKey fclGeometryKey(const Shape& shape) {
  return visitShape(shape, [](const auto& s) { return KindOf<decltype(s)>::fclGeometry(s); });
}

}  // namespace tumble::collision::detail
