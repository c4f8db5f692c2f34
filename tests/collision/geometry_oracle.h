#pragma once
// Independent geometry for the collision tests: analytic signed distances (negative inside) in
// Tumble's frames, written from the definitions, not from the library's code.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "tumble/collision/shape.h"
#include "tumble/math.h"

namespace tumble::collision::test {

inline Quat rotation(double angle, const Vec3& axis) {
  return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

inline Pose at(const Vec3& position, const Quat& orientation = Quat::Identity()) {
  return {position, orientation};
}

inline double degrees(double d) { return d * std::numbers::pi / 180.0; }

/// Distance from (px, py) to the segment (ax, ay)-(bx, by) in a plane.
inline double segmentDistance2d(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax;
  const double dy = by - ay;
  const double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(ax + t * dx - px, ay + t * dy - py);
}

inline double signedDistanceLocal(const Shape& shape, const Vec3& p) {
  if (const auto* s = std::get_if<Sphere>(&shape)) {
    return p.norm() - s->radius;
  }
  if (const auto* b = std::get_if<Box>(&shape)) {
    const Vec3 q = p.cwiseAbs() - b->halfExtents;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  // Cone, axis +y, apex at +h/2: in the (radial, y) half-plane the solid is the triangle
  // (0,-h/2), (r,-h/2), (0,h/2); the distance is to its base and slant edges.
  const auto& c = std::get<Cone>(shape);
  const double half = c.height / 2.0;
  const double rho = std::hypot(p.x(), p.z());
  const double d = std::min(segmentDistance2d(rho, p.y(), 0.0, -half, c.radius, -half),
                            segmentDistance2d(rho, p.y(), c.radius, -half, 0.0, half));
  const bool inside =
      p.y() >= -half && p.y() <= half && rho <= c.radius * (half - p.y()) / c.height;
  return inside ? -d : d;
}

inline double signedDistance(const Shape& shape, const Pose& pose, const Vec3& world) {
  return signedDistanceLocal(shape, pose.orientation.conjugate() * (world - pose.position));
}

/// The shape's lowest world y.
inline double lowestY(const Shape& shape, const Pose& pose) {
  if (const auto* s = std::get_if<Sphere>(&shape)) {
    return pose.position.y() - s->radius;
  }
  double lowest = 1e300;
  if (const auto* b = std::get_if<Box>(&shape)) {
    for (int i = 0; i < 8; ++i) {
      const Vec3 corner((i & 1 ? 1 : -1) * b->halfExtents.x(),
                        (i & 2 ? 1 : -1) * b->halfExtents.y(),
                        (i & 4 ? 1 : -1) * b->halfExtents.z());
      lowest = std::min(lowest, pose.transformPoint(corner).y());
    }
    return lowest;
  }
  // The base circle about world axis a dips r * sqrt(1 - a_y^2) below its centre; the apex
  // is the only other candidate.
  const auto& c = std::get<Cone>(shape);
  const Vec3 axis = pose.orientation * Vec3::UnitY();
  const double apex = pose.position.y() + axis.y() * c.height / 2.0;
  const double rim = pose.position.y() - axis.y() * c.height / 2.0 -
                     c.radius * std::sqrt(std::max(0.0, 1.0 - axis.y() * axis.y()));
  return std::min(apex, rim);
}

}  // namespace tumble::collision::test
