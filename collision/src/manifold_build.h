#pragma once
// Contact points for one pair from FCL's normal and depth: the supporting features of both shapes
// along the normal are clipped against each other, since FCL itself gives one point that jumps
// across a flat footprint (and several only for box-box).

#include <array>
#include <cstddef>
#include <span>

#include "fcl_adapter.h"
#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision::detail {

struct SurfacePair {
  Vec3 onA = Vec3::Zero();  ///< m, world, on A's surface
  Vec3 onB = Vec3::Zero();  ///< m, world, on B's surface
  double depth = 0.0;       ///< m, (onA - onB) . normal
};

/// Up to kMaxManifoldPoints pairs for the contact, written to `out`; returns how many (>= 1).
std::size_t buildContactPoints(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                               const FclContact& contact, double margin,
                               std::array<SurfacePair, kMaxManifoldPoints>& out);

/// Picks at most kMaxManifoldPoints of `points` that keep the deepest point and the largest area
/// seen along `normal`; writes their indices to `chosen` in a deterministic order, returns how
/// many.
std::size_t reduceToFour(std::span<const SurfacePair> points, const Vec3& normal,
                         std::array<std::size_t, kMaxManifoldPoints>& chosen);

}  // namespace tumble::collision::detail
