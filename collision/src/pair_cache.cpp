#include "pair_cache.h"

#include <algorithm>
#include <cmath>

#include "shapes/shape_dispatch.h"
#include "tumble/collision/collision_world.h"

namespace tumble::collision::detail {

void CacheGeometry::place(const Pose& local, const Pose& world) {
  worldPose = world;
  worldRotation = world.orientation.toRotationMatrix();
  const Pose body = world * local.inverse();
  bodyRotation = body.orientation.toRotationMatrix();
  bodyPosition = body.position;
}

void CacheGeometry::measure(const Shape& shape) {
  reach = shapeReach(shape);
  size = shapeSize(shape);
}

double pairCacheTolerance(double sizeA, double sizeB, double margin) {
  return std::min({kPairCacheDistance, kPairCacheAngle * std::min(sizeA, sizeB),
                   kPairCacheMarginShare * margin});
}

void recordBuild(Manifold& m, const Pose& shapeA, const Pose& shapeB, double margin) {
  m.build.valid = true;
  m.build.relativePose = shapeA.inverse() * shapeB;
  m.build.normalInA = shapeA.orientation.conjugate() * m.normal;
  m.build.margin = margin;
}

namespace {

/// rad: the angle of the rotation `q` (of either sign).
double rotationAngle(const Quat& q) { return 2.0 * std::asin(std::min(1.0, q.vec().norm())); }

/// The origin of the first frame seen from the second, for the relative pose second-in-first.
Vec3 inverseOrigin(const Pose& relative) {
  return relative.orientation.conjugate() * (-relative.position);
}

/// How the pair's relative pose has changed since it was `relative` (B's frame in A's).
struct PoseChange {
  double angle;  ///< rad, the relative turn
  Vec3 centres;  ///< m, world, from A's frame origin to B's now
  /// m: how far B's origin moved in A's frame, plus the turn times B's reach: no point of B moved
  /// further relative to A.
  double movedB;
};

PoseChange poseChangeSince(const Pose& relative, const CacheGeometry& a, const CacheGeometry& b) {
  const Quat turn = a.worldPose.orientation.conjugate() * b.worldPose.orientation;
  const double angle = rotationAngle(relative.orientation.conjugate() * turn);
  const Vec3 centres = b.worldPose.position - a.worldPose.position;
  const Vec3 originB = a.worldRotation.transpose() * centres;
  return {angle, centres, (originB - relative.position).norm() + angle * b.reach};
}

/// The same seen from B: how far A's origin moved in B's frame, plus the turn times `reachA`.
/// When A is a small body on a large B, this is the tighter bound.
double movedA(const Pose& relative, const PoseChange& change, const CacheGeometry& b,
              double reachA) {
  const Vec3 originA = b.worldRotation.transpose() * -change.centres;
  return (originA - inverseOrigin(relative)).norm() + change.angle * reachA;
}

}  // namespace

bool refreshFromCache(const Manifold& cached, const CacheGeometry& a, const CacheGeometry& b,
                      double margin, Manifold& out) {
  const ManifoldBuild& build = cached.build;
  // The margin decides which points the narrowphase keeps, so a manifold built with another one
  // is not the manifold this margin would give.
  if (!build.valid || build.margin != margin || cached.pointCount == 0) {
    return false;
  }
  const double tolerance = pairCacheTolerance(a.size, b.size, margin);
  if (!(tolerance > 0.0)) {
    return false;
  }
  const PoseChange change = poseChangeSince(build.relativePose, a, b);
  const double angle = change.angle;
  if (!(angle <= kPairCacheAngle)) {
    return false;
  }
  // How far a point of B moved in A's frame, bounded two ways: as seen from A; or as seen from B,
  // plus what turning the frame does to the gap vector between the anchors (at most margin plus
  // depth long).
  double longest = margin;
  for (const ContactPoint& p : cached.contacts()) {
    longest = std::max(longest, margin + std::abs(p.depth));
  }
  if (!(change.movedB <= tolerance) &&
      !(movedA(build.relativePose, change, b, a.reach + longest) <= tolerance)) {
    return false;
  }

  const Vec3 normal = (a.worldRotation * build.normalInA).normalized();
  out.a = cached.a;
  out.b = cached.b;
  out.ownerA = cached.ownerA;
  out.ownerB = cached.ownerB;
  out.normal = normal;
  if (normal == cached.normal) {
    // A resting on a static A, for one: the tangents are a function of the normal alone.
    out.tangent1 = cached.tangent1;
    out.tangent2 = cached.tangent2;
  } else {
    tangentBasis(normal, out.tangent1, out.tangent2);
  }
  out.build = build;
  out.pointCount = 0;
  // A freshly built point has its anchors on one line along the normal; one that drifted across
  // it by more than the pose allows no longer faces the other surface.
  const double slideLimit = 2.0 * tolerance + angle * longest;
  for (std::size_t i = 0; i < cached.pointCount; ++i) {
    const ContactPoint& p = cached.points[i];
    const Vec3 onA = a.bodyRotation * p.localA + a.bodyPosition;
    const Vec3 onB = b.bodyRotation * p.localB + b.bodyPosition;
    const Vec3 gap = onA - onB;
    const double depth = gap.dot(normal);
    if (depth < -margin || (gap - depth * normal).norm() > slideLimit) {
      continue;
    }
    ContactPoint& q = out.points[out.pointCount++];
    q = p;
    q.position = 0.5 * (onA + onB);
    q.depth = depth;
    q.refreshedFrom = static_cast<std::uint8_t>(i);
  }
  return out.pointCount > 0;
}

ApartPair recordApart(ColliderId a, ColliderId b, const Pose& shapeA, const Pose& shapeB,
                      double gap) {
  return {a, b, shapeA.inverse() * shapeB, gap};
}

bool stillApart(const ApartPair& apart, const CacheGeometry& a, const CacheGeometry& b,
                double margin) {
  // The distance between two sets shrinks by no more than any point of one moves relative to
  // the other, and either set may be taken as the one standing still.
  const double clearance = apart.gap - margin - kApartSlack;
  if (!(clearance > 0.0)) {
    return false;
  }
  const PoseChange change = poseChangeSince(apart.relativePose, a, b);
  return change.movedB < clearance || movedA(apart.relativePose, change, b, a.reach) < clearance;
}

}  // namespace tumble::collision::detail
