#include "separation_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

namespace tumble::collision::detail {
namespace {

/// The shape's bounding box in its own frame: the shape itself for a box.
Vec3 boundingHalfExtents(const Shape& shape) {
  if (const auto* s = std::get_if<Sphere>(&shape)) {
    return Vec3::Constant(s->radius);
  }
  if (const auto* b = std::get_if<Box>(&shape)) {
    return b->halfExtents;
  }
  const auto& c = std::get<Cone>(shape);
  return Vec3(c.radius, 0.5 * c.height, c.radius);
}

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
    const double radiusA = (ra.transpose() * axis).cwiseAbs().dot(ea);
    const double radiusB = (rb.transpose() * axis).cwiseAbs().dot(eb);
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
  const auto* sphereA = std::get_if<Sphere>(&a);
  const auto* sphereB = std::get_if<Sphere>(&b);
  if (sphereA != nullptr && sphereB != nullptr) {
    return (poseB.position - poseA.position).norm() - sphereA->radius - sphereB->radius;
  }
  if (sphereA != nullptr) {
    return pointBoxDistance(poseA.position, boundingHalfExtents(b), poseB) - sphereA->radius;
  }
  if (sphereB != nullptr) {
    return pointBoxDistance(poseB.position, boundingHalfExtents(a), poseA) - sphereB->radius;
  }
  return boxGap(boundingHalfExtents(a), poseA, boundingHalfExtents(b), poseB);
}

}  // namespace tumble::collision::detail
