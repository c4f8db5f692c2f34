#pragma once
// The pair cache: a manifold whose two colliders have hardly moved relative to each other since
// the narrowphase built it is refreshed from its anchors instead of being built again; a pair the
// narrowphase found apart stays apart, without asking it again, until its colliders have moved
// relative to each other by the gap's excess over the margin.

#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// What the cache test needs of one collider, worked out once per pose.
struct CacheGeometry {
  Pose worldPose;                         ///< the shape's frame in the world
  Mat3 worldRotation = Mat3::Identity();  ///< worldPose's rotation
  Mat3 bodyRotation = Mat3::Identity();   ///< the body's frame in the world (the anchors are in it)
  Vec3 bodyPosition = Vec3::Zero();       ///< m
  double reach = 0.0;  ///< m, the farthest point of the shape from its frame's origin
  double size = 0.0;   ///< m, the smallest radius, half extent or half height of the shape

  /// Sets the pose fields for a shape at `world` whose frame is `local` in its body's frame.
  void place(const Pose& local, const Pose& world);
  /// Sets reach and size from the shape.
  void measure(const Shape& shape);
};

/// m: how far any point of one collider may have moved relative to the other before the pair's
/// manifold is built again; 0 (never reuse) when the margin is 0.
double pairCacheTolerance(double sizeA, double sizeB, double margin);

/// Records in `m.build` that the narrowphase built `m` (normal in world) at these poses.
void recordBuild(Manifold& m, const Pose& shapeA, const Pose& shapeB, double margin);

/// The manifold `cached` (of the previous update, anchors in the bodies' frames) refreshed to the
/// colliders' current poses into `out`, when its build pose is near enough and at least one point
/// is still within the margin. False when the narrowphase must run instead; `out` is then
/// unspecified. Each point kept names the cached point it is (ContactPoint::refreshedFrom).
bool refreshFromCache(const Manifold& cached, const CacheGeometry& a, const CacheGeometry& b,
                      double margin, Manifold& out);

/// m: the clearance a recorded gap must keep beyond the margin to keep a pair apart. The gap is a
/// lower bound from the support functions, good to round-off; 0.1 mm more leaves no doubt that
/// the narrowphase would answer the same, and in a pile whose apart pairs lie centimetres apart it
/// costs nothing.
inline constexpr double kApartSlack = 1e-4;

/// A candidate pair the narrowphase found apart beyond its margin, and a lower bound on its gap.
struct ApartPair {
  ColliderId a = 0;   ///< the lower id
  ColliderId b = 0;   ///< the higher id
  Pose relativePose;  ///< B's shape frame in A's shape frame when the gap was measured
  double gap = 0.0;   ///< m, a lower bound, beyond the margin of then
};

/// The pair (a, b), whose shapes are at these poses, found `gap` apart.
ApartPair recordApart(ColliderId a, ColliderId b, const Pose& shapeA, const Pose& shapeB,
                      double gap);

/// Whether the narrowphase would certainly find `apart`'s pair apart beyond `margin` at the
/// colliders' current poses: no point of either has moved relative to the other by as much as the
/// gap exceeds the margin (less kApartSlack). Only a certainty skips the narrowphase, so the
/// answer never depends on whether the entry is there: a world restored from a snapshot, which
/// holds none, goes on exactly as the saved one.
bool stillApart(const ApartPair& apart, const CacheGeometry& a, const CacheGeometry& b,
                double margin);

}  // namespace tumble::collision::detail
