#pragma once
// The narrowphase on already validated input, with FCL geometry the caller keeps.

#include <optional>

#include "fcl_adapter.h"
#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

/// Anchors are in the shapes' own frames; ids are 0..count-1. When the pair is certainly apart
/// beyond the margin, `*apartBy` (if given) is set to a lower bound on its gap (m) that exceeds
/// the margin.
std::optional<Manifold> collideChecked(const Shape& a, const FclShape& fa, const Pose& poseA,
                                       const Shape& b, const FclShape& fb, const Pose& poseB,
                                       double margin, double* apartBy = nullptr);

}  // namespace tumble::collision::detail
