#include "separation_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shapes/shape_dispatch.h"

namespace tumble::collision::detail {
namespace {

/// m: the distance from `point` to the box (0 inside it).
double pointBoxDistance(const Vec3& point, const Vec3& halfExtents, const Pose& pose) {
  const Vec3 local = pose.inverseTransformPoint(point);
  const Vec3 outside = (local.cwiseAbs() - halfExtents).cwiseMax(0.0);
  return outside.norm();
}

/// m: the widest gap between two oriented boxes along their face normals and edge crossings.
double boxGap(const Vec3& ea, const Pose& pa, const Vec3& eb, const Pose& pb) {
  const Mat3 ra = pa.orientation.toRotationMatrix();
  const Mat3 rb = pb.orientation.toRotationMatrix();
  const Vec3 centres = pb.position - pa.position;
  double widest = -std::numeric_limits<double>::infinity();
  auto along = [&](const Vec3& axis) {
    const double radiusA = ShapeKind<Box>::supportReach(Box{ea}, ra.transpose() * axis);
    const double radiusB = ShapeKind<Box>::supportReach(Box{eb}, rb.transpose() * axis);
    widest = std::max(widest, std::abs(axis.dot(centres)) - radiusA - radiusB);
  };
  for (int i = 0; i < 3; ++i) {
    along(ra.col(i));
    along(rb.col(i));
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Vec3 cross = ra.col(i).cross(rb.col(j));
      const double length = cross.norm();
      // Near-parallel edges give no axis the face normals do not already cover.
      if (length > 1e-6) {
        along(cross / length);
      }
    }
  }
  return widest;
}

}  // namespace

double separationLowerBound(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB) {
  // A ball's bound is exact; any other shape stands in as its bounding box.
  const BoundingVolume boundA = boundingVolume(a);
  const BoundingVolume boundB = boundingVolume(b);
  const Vec3& extentsA = boundA.halfExtents;
  const Vec3& extentsB = boundB.halfExtents;
  if (boundA.isBall && boundB.isBall) {
    return (poseB.position - poseA.position).norm() - extentsA.x() - extentsB.x();
  }
  if (boundA.isBall) {
    return pointBoxDistance(poseA.position, extentsB, poseB) - extentsA.x();
  }
  if (boundB.isBall) {
    return pointBoxDistance(poseB.position, extentsA, poseA) - extentsB.x();
  }
  return boxGap(extentsA, poseA, extentsB, poseB);
}

}  // namespace tumble::collision::detail
