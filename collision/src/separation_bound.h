#pragma once
// A cheap lower bound on the distance between two shapes, so that a candidate pair whose boxes
// overlap but whose shapes are clearly further apart than the margin skips the narrowphase.

#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// m: how much further apart than the bound says FCL's distance may still report a pair (GJK
/// is good to about 1e-6 m): a pair is skipped only when the bound exceeds the margin by this,
/// so every pair skipped is one the narrowphase would have reported apart.
inline constexpr double kSeparationSlack = 1e-5;

/// m: a lower bound on the distance between the shapes at their poses (<= 0 when they may
/// touch). Exact for sphere-sphere and sphere-box; otherwise the widest gap along the 15
/// separating axes of the shapes' bounding boxes (a cone's is its base disc swept up its height).
double separationLowerBound(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB);

}  // namespace tumble::collision::detail
