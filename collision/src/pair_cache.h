#pragma once
// The pair cache: a manifold whose two colliders have hardly moved relative to each other since
// the narrowphase built it is refreshed from its anchors instead of being built again.

#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// What the cache test needs of one collider.
struct CacheGeometry {
  Pose localPose;  ///< the shape's frame in its body's frame (the anchors are in the body's)
  Pose worldPose;  ///< the shape's frame in the world
  double reach;    ///< m, the farthest point of the shape from its frame's origin
  double size;     ///< m, the smallest radius, half extent or half height of the shape
};

/// m: `reach` for cacheGeometry.
double shapeReach(const Shape& shape);
/// m: `size` for cacheGeometry.
double shapeSize(const Shape& shape);

/// m: how far any point of one collider may have moved relative to the other before the pair's
/// manifold is built again; 0 (never reuse) when the margin is 0.
double pairCacheTolerance(double sizeA, double sizeB, double margin);

/// Records in `m.build` that the narrowphase built `m` (normal in world) at these poses.
void recordBuild(Manifold& m, const Pose& shapeA, const Pose& shapeB, double margin);

/// The manifold `cached` (of the previous update, anchors in the bodies' frames) refreshed to the
/// colliders' current poses into `out`, when its build pose is near enough and at least one point
/// is still within the margin. False when the narrowphase must run instead; `out` is then
/// unspecified. Ids, ages and impulses are copied; persistence matching runs afterwards as for a
/// fresh manifold.
bool refreshFromCache(const Manifold& cached, const CacheGeometry& a, const CacheGeometry& b,
                      double margin, Manifold& out);

}  // namespace tumble::collision::detail
