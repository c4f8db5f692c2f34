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

/// How a pattern search steps: from `first` (rad), halved after every miss until it is below
/// kFinestPolishStep, and multiplied by `growth` after every move, up to kWidestPolishStep.
struct PolishSteps {
  double first;
  double growth;
};

inline constexpr double kWidestPolishStep = 0.1;
inline constexpr double kFinestPolishStep = 1e-5;
/// From a start that may be degrees off (MPR's direction): wide first steps, never widened.
inline constexpr PolishSteps kColdPolish{kWidestPolishStep, 1.0};
/// From a start that is often already the answer: the first round of steps is about the finest,
/// so a start that is the answer costs four evaluations (in a settling pile, half of the
/// searches from MPR's direction ended where they began), and each move doubles the step, so
/// that an answer further off is still reached in a few moves.
inline constexpr PolishSteps kWarmPolish{1.25 * kFinestPolishStep, 2.0};

/// Pattern search on the unit sphere, from `start` (or from `otherStart`, where given and it
/// overlaps less), for the direction of least overlap (for a separated pair: of largest
/// separation) near it; `overlap` gets the overlap along it.
Vec3 leastOverlapNear(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                      const Vec3& start, double& overlap, const PolishSteps& steps = kColdPolish,
                      const Vec3* otherStart = nullptr);

/// `contact` with a better normal where one is found. MPR's depth is right but its direction
/// can be degrees off: a cone standing on a box got a normal tilted 10 degrees at 0.1 mm
/// overlap (and lost its footprint for a step); a box touching a cone's slant one 15 degrees
/// off. A face direction (box face, cone base) that explains the depth is taken as it is exact;
/// otherwise, for pairs with a cone, the direction of least overlap near MPR's, or near `hintInA`
/// (the pair's normal at its last build, in A's frame) where that overlaps less.
FclContact refineNormal(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                        FclContact contact, const Vec3* hintInA = nullptr);

}  // namespace tumble::collision::detail
