#pragma once
// Contact manifolds: what the narrowphase reports for one pair of colliders. Geometry only: what
// persists of a contact from step to step (point ids, impulses) is the engine's.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "tumble/math.h"

namespace tumble::collision {

/// Collider handles are never reused, so an id seen in an end event cannot name a newer collider.
using ColliderId = std::uint32_t;

/// Points a manifold keeps at most: enough to support a face, reduced to the largest area.
inline constexpr std::size_t kMaxManifoldPoints = 4;

/// Marks a point the narrowphase found, as opposed to one the pair cache carried over.
inline constexpr std::uint8_t kNotRefreshed = 0xFF;

/// One point of contact: where the two surfaces meet, and how deep.
struct ContactPoint {
  Vec3 position = Vec3::Zero();  ///< m, world, midway between the two surfaces
  Vec3 localA = Vec3::Zero();    ///< m, the point on A's surface in A's body frame
  Vec3 localB = Vec3::Zero();    ///< m, the point on B's surface in B's body frame
  double depth = 0.0;            ///< m, > 0 overlapping, < 0 a speculative gap of -depth
  /// For a point that continues one of the pair's manifold of the previous update, that point's
  /// index there: a point the pair cache refreshed from its anchors (the same pair of material
  /// points), or the one point of a pair answered in closed form that touched before (the same
  /// contact; two balls, a ball and a box). kNotRefreshed for a point the narrowphase found, which
  /// a caller that keeps state per point must match itself.
  std::uint8_t refreshedFrom = kNotRefreshed;
};

/// Where the narrowphase last built a manifold. While the two colliders keep nearly this relative
/// pose, update() refreshes the points from their anchors instead of running the narrowphase
/// again (CollisionWorld::update, docs/collision.md).
struct ManifoldBuild {
  bool valid = false;              ///< false: the next update() runs the narrowphase for this pair
  Pose relativePose;               ///< m and unit quaternion: B's shape frame in A's shape frame
  Vec3 normalInA = Vec3::UnitY();  ///< unit, the normal in A's shape frame
  double margin = 0.0;             ///< m, the speculative margin it was built with
};

/// The contact between one pair of colliders: a shared normal and up to four points.
struct Manifold {
  ColliderId a = 0;             ///< the lower id of the pair
  ColliderId b = 0;             ///< the higher id of the pair
  std::uint64_t ownerA = 0;     ///< the engine's opaque body handle of a
  std::uint64_t ownerB = 0;     ///< the engine's opaque body handle of b
  Vec3 normal = Vec3::UnitY();  ///< unit, world, from A to B
  /// A fixed function of the normal, so that a manifold whose normal stays keeps its tangents.
  Vec3 tangent1 = Vec3::UnitZ();
  Vec3 tangent2 = Vec3::UnitX();  ///< unit, world, perpendicular to the normal and tangent1
  std::array<ContactPoint, kMaxManifoldPoints> points{};  ///< the first pointCount are in use
  std::size_t pointCount = 0;                             ///< 0 to kMaxManifoldPoints
  ManifoldBuild build;  ///< the pose its points were found at, for reusing them

  /// The points in use, writable.
  std::span<ContactPoint> contacts() { return {points.data(), pointCount}; }
  /// The points in use.
  std::span<const ContactPoint> contacts() const { return {points.data(), pointCount}; }
  /// The largest depth of the points, m.
  double maxDepth() const;
};

/// A deterministic orthonormal pair perpendicular to the unit `normal`.
void tangentBasis(const Vec3& normal, Vec3& tangent1, Vec3& tangent2);

}  // namespace tumble::collision
