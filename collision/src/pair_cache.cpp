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
  const Quat turn = a.worldPose.orientation.conjugate() * b.worldPose.orientation;
  const double angle = rotationAngle(build.relativePose.orientation.conjugate() * turn);
  if (!(angle <= kPairCacheAngle)) {
    return false;
  }
  // How far a point of B moved in A's frame, bounded two ways: B's origin moved plus the turn
  // times B's reach; or A's origin seen from B plus the turn times A's reach, plus what turning
  // the frame does to the gap vector between the anchors (at most margin plus depth long). The
  // second is the tight one when A is a small body on a large one.
  const Vec3 centres = b.worldPose.position - a.worldPose.position;
  const Vec3 originB = a.worldRotation.transpose() * centres;
  const double movedB = (originB - build.relativePose.position).norm() + angle * b.reach;
  double longest = margin;
  for (const ContactPoint& p : cached.contacts()) {
    longest = std::max(longest, margin + std::abs(p.depth));
  }
  if (!(movedB <= tolerance)) {
    const Vec3 originA = b.worldRotation.transpose() * -centres;
    const double movedA =
        (originA - inverseOrigin(build.relativePose)).norm() + angle * (a.reach + longest);
    if (!(movedA <= tolerance)) {
      return false;
    }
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
  for (const ContactPoint& p : cached.contacts()) {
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
    q.age = p.age + 1;
    const Vec3 friction =
        p.tangentImpulse[0] * cached.tangent1 + p.tangentImpulse[1] * cached.tangent2;
    q.tangentImpulse = {friction.dot(out.tangent1), friction.dot(out.tangent2)};
  }
  return out.pointCount > 0;
}

}  // namespace tumble::collision::detail
