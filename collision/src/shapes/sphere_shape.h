#pragma once
// The sphere: a ball of `radius` about its frame's origin.

#include <cmath>
#include <cstddef>
#include <numbers>

#include "shape_kind.h"

namespace tumble::collision::detail {

template <>
struct ShapeKind<Sphere> {
  static constexpr const char* kName = "sphere";

  static void validate(const Sphere& s, const std::string& prefix) {
    requirePositiveSize(s.radius, prefix + ".radius");
  }

  static double volume(const Sphere& s) {
    return 4.0 / 3.0 * std::numbers::pi * s.radius * s.radius * s.radius;
  }

  static Vec3 centroid(const Sphere&) { return Vec3::Zero(); }

  static Aabb aabb(const Sphere& s, const Pose& pose) {
    const Vec3 r = Vec3::Constant(s.radius);
    return {pose.position - r, pose.position + r};
  }

  static Vec3 boundingHalfExtents(const Sphere& s) { return Vec3::Constant(s.radius); }
  static constexpr bool kIsBall = true;

  static double reach(const Sphere& s) { return s.radius; }
  static double size(const Sphere& s) { return s.radius; }

  static Feature supportFeature(const Sphere& s, const Pose& pose, const Vec3& direction) {
    Feature f;
    f.vertices[0] = pose.position + s.radius * direction;
    f.count = 1;
    f.fromNormal = true;
    return f;
  }

  static double supportReach(const Sphere& s, const Vec3& local) { return s.radius * local.norm(); }

  static std::size_t faceDirections(const Sphere&, const Pose&, std::array<Vec3, 3>&) { return 0; }
  /// FCL's sphere pairs are exact.
  static constexpr bool kPolishNormal = false;

  static LocalRayHit rayCast(const Sphere& s, const Vec3& o, const Vec3& d) {
    LocalRayHit hit;
    const double r2 = s.radius * s.radius;
    const double b = o.dot(d);
    const double c = o.squaredNorm() - r2;
    if (c <= 0.0) {
      hit.inside = true;
      return hit;
    }
    const double disc = grazingClamp(b * b - c, b * b + r2);
    if (disc < 0.0) {
      return hit;
    }
    // With c > 0 both roots share a sign; a negative one means the sphere is behind.
    const double t = -b - std::sqrt(disc);
    if (t >= 0.0) {
      hit.t = t;
      hit.normal = (o + t * d).normalized();
    }
    return hit;
  }

  static FclGeometryKey fclGeometry(const Sphere& s) {
    return {FclGeometryKey::Primitive::Sphere, {s.radius, 0.0, 0.0}};
  }
};

}  // namespace tumble::collision::detail
