#pragma once
// A second opinion on FCL's contact normal from the shapes' own face directions.

#include "fcl_adapter.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// m: how far B reaches back past A's furthest point along the unit `normal` (from A to B):
/// max over A of n.x minus min over B of n.x. Positive is overlap, negative a gap. For convex
/// shapes this is never less than the true penetration depth (nor more than minus the true
/// distance), and the two are equal along the true normal.
double overlapAlong(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                    const Vec3& normal);

/// Pattern search on the unit sphere, from `start`, for the direction of least overlap (for a
/// separated pair: of largest separation) near it; `overlap` gets the overlap along it.
Vec3 leastOverlapNear(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                      const Vec3& start, double& overlap);

/// `contact` with a better normal where one is found. MPR's depth is right but its direction
/// can be degrees off: a cone standing on a box got a normal tilted 10 degrees at 0.1 mm
/// overlap (and lost its footprint for a step); a box touching a cone's slant one 15 degrees
/// off. A face direction (box face, cone base) that explains the depth is taken as it is exact;
/// otherwise, for pairs with a cone, the direction of least overlap near MPR's.
FclContact refineNormal(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                        FclContact contact);

}  // namespace tumble::collision::detail
