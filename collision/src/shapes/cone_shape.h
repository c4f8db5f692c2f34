#pragma once
// The cone: a solid right circular cone about the frame's +y axis, apex at +height/2, base disc
// of `radius` at -height/2, centroid at -height/4.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "shape_kind.h"

namespace tumble::collision::detail {

/// The cone's base disc is represented by this many rim points (a multiple of 4, so that the
/// area-keeping reduction can pick an inscribed square).
inline constexpr std::size_t kConeRimPoints = 16;
static_assert(kConeRimPoints <= kMaxFeatureVertices);

/// Unit directions of the base disc's rim points, computed once: 32 trig calls per cone contact
/// were most of the manifold build's cost.
inline const std::array<std::array<double, 2>, kConeRimPoints> kConeRim = [] {
  std::array<std::array<double, 2>, kConeRimPoints> rim{};
  for (std::size_t k = 0; k < kConeRimPoints; ++k) {
    const double angle =
        2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(kConeRimPoints);
    rim[k] = {std::cos(angle), std::sin(angle)};
  }
  return rim;
}();

template <>
struct ShapeKind<Cone> {
  static constexpr const char* kName = "cone";

  static void validate(const Cone& c, const std::string& prefix) {
    requirePositiveSize(c.radius, prefix + ".radius");
    requirePositiveSize(c.height, prefix + ".height");
  }

  static double volume(const Cone& c) {
    return std::numbers::pi * c.radius * c.radius * c.height / 3.0;
  }

  static Vec3 centroid(const Cone& c) {
    // A solid cone's centroid lies a quarter of the height above its base; the frame's origin
    // is half-way up, so the centroid sits a quarter of the height below it.
    return Vec3(0.0, -c.height / 4.0, 0.0);
  }

  static Aabb aabb(const Cone& c, const Pose& pose) {
    // A cone is the hull of its apex and its base circle; the circle of radius r about axis a
    // reaches r * sqrt(1 - a_i^2) along world axis i.
    const Mat3 rotation = pose.orientation.toRotationMatrix();
    const Vec3 axis = rotation.col(1);
    const Vec3 apex = pose.position + 0.5 * c.height * axis;
    const Vec3 base = pose.position - 0.5 * c.height * axis;
    Vec3 rim;
    for (int i = 0; i < 3; ++i) {
      rim[i] = c.radius * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
    }
    return {(base - rim).cwiseMin(apex), (base + rim).cwiseMax(apex)};
  }

  /// The base disc swept up the height.
  static Vec3 boundingHalfExtents(const Cone& c) {
    return Vec3(c.radius, 0.5 * c.height, c.radius);
  }
  static constexpr bool kIsBall = false;

  static double reach(const Cone& c) { return std::hypot(c.radius, 0.5 * c.height); }
  static double size(const Cone& c) { return std::min(c.radius, 0.5 * c.height); }

  static Feature supportFeature(const Cone& cone, const Pose& pose, const Vec3& direction) {
    const Vec3 u = pose.orientation.conjugate() * direction;
    const double r = cone.radius;
    const double half = 0.5 * cone.height;
    const double radial = std::hypot(u.x(), u.z());
    Feature f;
    if (u.y() < 0.0 && radial < kSinFeature) {
      // The base disc, as a polygon of rim points.
      const Mat3 rotation = pose.orientation.toRotationMatrix();
      for (std::size_t k = 0; k < kConeRimPoints; ++k) {
        f.vertices[k] =
            pose.position + rotation * Vec3(r * kConeRim[k][0], -half, r * kConeRim[k][1]);
      }
      f.count = kConeRimPoints;
      f.faceNormal = pose.orientation * Vec3(0.0, -1.0, 0.0);
      return f;
    }
    const Vec3 apex = pose.transformPoint(Vec3(0.0, half, 0.0));
    if (radial < 1e-12) {
      f.vertices[0] = apex;  // straight up (straight down was the base)
      f.count = 1;
      return f;
    }
    const double ex = u.x() / radial;
    const double ez = u.z() / radial;
    const Vec3 rim = pose.transformPoint(Vec3(r * ex, -half, r * ez));
    // The outward normal of the slant line under u: radial part height/slant, axial radius/slant.
    const double slant = std::hypot(r, cone.height);
    const double alongSlantNormal = (radial * cone.height + u.y() * r) / slant;
    if (alongSlantNormal > kCosFeature) {
      f.vertices[0] = rim;
      f.vertices[1] = apex;
      f.count = 2;
      return f;
    }
    // Apex against rim point: u.apex - u.rim = u_y * height - radial * r.
    f.vertices[0] = u.y() * cone.height > radial * r ? apex : rim;
    f.count = 1;
    return f;
  }

  static double supportReach(const Cone& cone, const Vec3& local) {
    const double apex = 0.5 * cone.height * local.y();
    // `local` is a unit direction, so its squares can neither overflow nor matter when they
    // underflow: a plain root, where std::hypot's guards against both took 8% of a settling
    // pile's step (the normal polish asks for it about a hundred times a cone pair).
    const double radial = std::sqrt(local.x() * local.x() + local.z() * local.z());
    const double rim = -0.5 * cone.height * local.y() + cone.radius * radial;
    return std::max(apex, rim);
  }

  /// The base's normal, along the axis.
  static std::size_t faceDirections(const Cone&, const Pose& pose, std::array<Vec3, 3>& out) {
    out[0] = pose.orientation * Vec3::UnitY();
    return 1;
  }
  /// MPR's normal on a cone's slant, rim or apex can be degrees off.
  static constexpr bool kPolishNormal = true;

  static LocalRayHit rayCast(const Cone& cone, const Vec3& o, const Vec3& d) {
    LocalRayHit hit;
    const double half = 0.5 * cone.height;
    const double k = cone.radius / cone.height;  // radius per unit of distance below the apex
    const double k2 = k * k;
    auto radiusSq = [](const Vec3& p) { return p.x() * p.x() + p.z() * p.z(); };
    const double w0 = half - o.y();  // distance below the apex
    if (o.y() >= -half && w0 >= 0.0 && radiusSq(o) <= k2 * w0 * w0) {
      hit.inside = true;
      return hit;
    }
    // The base disc.
    if (d.y() != 0.0) {
      const double t = (-half - o.y()) / d.y();
      if (t >= 0.0 && radiusSq(o + t * d) <= cone.radius * cone.radius) {
        hit.t = t;
        hit.normal = -Vec3::UnitY();
      }
    }
    // The slant: x^2 + z^2 = k^2 (half - y)^2 with 0 <= half - y <= height.
    const double a = d.x() * d.x() + d.z() * d.z() - k2 * d.y() * d.y();
    const double b = 2.0 * (o.x() * d.x() + o.z() * d.z() + k2 * w0 * d.y());
    const double c = radiusSq(o) - k2 * w0 * w0;
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    double roots[2] = {kInfinity, kInfinity};
    if (std::abs(a) > 1e-12) {
      const double disc = grazingClamp(b * b - 4.0 * a * c, b * b + std::abs(4.0 * a * c));
      if (disc >= 0.0) {
        const double s = std::sqrt(disc);
        roots[0] = (-b - s) / (2.0 * a);
        roots[1] = (-b + s) / (2.0 * a);
      }
    } else if (std::abs(b) > 1e-300) {
      roots[0] = -c / b;  // a ray parallel to a generator meets the surface once
    }
    for (double t : roots) {
      if (!(t >= 0.0) || !(t < hit.t)) {
        continue;
      }
      const Vec3 p = o + t * d;
      const double w = half - p.y();
      if (w < 0.0 || w > cone.height) {
        continue;  // the mirrored nappe above the apex, or below the base
      }
      hit.t = t;
      const Vec3 gradient(p.x(), k2 * w, p.z());
      hit.normal = gradient.norm() > 1e-300 ? gradient.normalized() : Vec3::UnitY();
    }
    return hit;
  }

  static FclGeometryKey fclGeometry(const Cone& c) {
    return {FclGeometryKey::Primitive::Cone, {c.radius, c.height, 0.0}};
  }
};

}  // namespace tumble::collision::detail
