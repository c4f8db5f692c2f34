#pragma once
// The box: a cuboid of `halfExtents` about its frame's origin, edges along the frame's axes.

#include <cmath>
#include <cstddef>
#include <limits>

#include "../ray_slabs.h"
#include "shape_kind.h"

namespace tumble::collision::detail {

template <>
struct ShapeKind<Box> {
  static constexpr const char* kName = "box";

  static void validate(const Box& b, const std::string& prefix) {
    for (int i = 0; i < 3; ++i) {
      requirePositiveSize(b.halfExtents[i], prefix + ".half_extents[" + std::to_string(i) + "]");
    }
  }

  static double volume(const Box& b) { return 8.0 * b.halfExtents.prod(); }

  static Vec3 centroid(const Box&) { return Vec3::Zero(); }

  static Aabb aabb(const Box& b, const Pose& pose) {
    const Mat3 rotation = pose.orientation.toRotationMatrix();
    const Vec3 extent = rotation.cwiseAbs() * b.halfExtents;
    return {pose.position - extent, pose.position + extent};
  }

  static Vec3 boundingHalfExtents(const Box& b) { return b.halfExtents; }
  static constexpr bool kIsBall = false;

  static double reach(const Box& b) { return b.halfExtents.norm(); }
  static double size(const Box& b) { return b.halfExtents.minCoeff(); }

  static Feature supportFeature(const Box& box, const Pose& pose, const Vec3& direction) {
    const Vec3 u = pose.orientation.conjugate() * direction;
    const Vec3& h = box.halfExtents;
    // Signs of the corner furthest along u; an exact zero still picks a side deterministically.
    Vec3 sign;
    for (int i = 0; i < 3; ++i) {
      sign[i] = u[i] >= 0.0 ? 1.0 : -1.0;
    }
    int flatAxes = 0;
    int flat[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      if (std::abs(u[i]) < kSinFeature) {
        flat[flatAxes++] = i;
      }
    }
    Feature f;
    if (flatAxes >= 2) {
      // A face: u is close to the remaining axis.
      const int k = 3 - flat[0] - flat[1];
      const int i = flat[0];
      const int j = flat[1];
      const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int c = 0; c < 4; ++c) {
        Vec3 local;
        local[k] = sign[k] * h[k];
        local[i] = corners[c][0] * h[i];
        local[j] = corners[c][1] * h[j];
        f.vertices[c] = pose.transformPoint(local);
      }
      f.count = 4;
      Vec3 localNormal = Vec3::Zero();
      localNormal[k] = sign[k];
      f.faceNormal = pose.orientation * localNormal;
    } else if (flatAxes == 1) {
      // An edge along the one axis u is nearly perpendicular to.
      const int i = flat[0];
      Vec3 end = sign.cwiseProduct(h);
      end[i] = -h[i];
      f.vertices[0] = pose.transformPoint(end);
      end[i] = h[i];
      f.vertices[1] = pose.transformPoint(end);
      f.count = 2;
    } else {
      f.vertices[0] = pose.transformPoint(sign.cwiseProduct(h));
      f.count = 1;
    }
    return f;
  }

  static double supportReach(const Box& box, const Vec3& local) {
    return box.halfExtents.dot(local.cwiseAbs());
  }

  static std::size_t faceDirections(const Box&, const Pose& pose, std::array<Vec3, 3>& out) {
    for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = pose.orientation * Vec3::Unit(i);
    return 3;
  }
  /// FCL's box pairs are exact (SAT for two boxes).
  static constexpr bool kPolishNormal = false;

  static LocalRayHit rayCast(const Box& box, const Vec3& o, const Vec3& d) {
    LocalRayHit hit;
    const Vec3& h = box.halfExtents;
    if ((o.cwiseAbs().array() <= h.array()).all()) {
      hit.inside = true;
      return hit;
    }
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    SlabRange range{-kInfinity, kInfinity};
    if (!clipToSlabs(-h, h, o, d, range) || range.enter < 0.0) {
      return hit;
    }
    hit.t = range.enter;
    hit.normal = Vec3::Zero();
    hit.normal[range.enterAxis] = range.enterSign;
    return hit;
  }

  static FclGeometryKey fclGeometry(const Box& b) {
    // FCL boxes take full edge lengths.
    const Vec3 sides = 2.0 * b.halfExtents;
    return {FclGeometryKey::Primitive::Box, {sides.x(), sides.y(), sides.z()}};
  }
};

}  // namespace tumble::collision::detail
