#pragma once
// The narrowphase on already validated input, with FCL geometry the caller keeps.

#include "fcl_adapter.h"
#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// Whether the pair has a contact within the margin; if so, `out` gets its normal, tangents and
/// points (anchors in the shapes' own frames, ids 0..count-1, no impulses) and nothing else: its
/// ids, owners and build are the caller's, and its slots past pointCount keep whatever they
/// held. Built in place, because a pile pays this thousands of times a step while it falls and
/// a manifold is 672 bytes. When the pair is certainly apart beyond the margin, `*apartBy` (if
/// given) is set to a lower bound on its gap (m) that exceeds the margin. `normalHintInA` (unit,
/// in A's shape frame), where given, is the pair's normal at its last build: the normal's polish
/// starts there when it is the better start.
bool collideChecked(const Shape& a, const FclShape& fa, const Pose& poseA, const Shape& b,
                    const FclShape& fb, const Pose& poseB, double margin, Manifold& out,
                    double* apartBy = nullptr, const Vec3* normalHintInA = nullptr);

}  // namespace tumble::collision::detail
