#include "normal_refinement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "shapes/shape_dispatch.h"
#include "tumble/collision/manifold.h"

namespace tumble::collision::detail {

double overlapAlong(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                    const Vec3& normal) {
  return supportDistance(a, poseA, normal) + supportDistance(b, poseB, -normal);
}

namespace {

constexpr int kMaxMoves = 64;

}  // namespace

// The overlap along a direction is the support function of the shapes' Minkowski difference,
// whose minimum over directions is the penetration depth (or minus the distance).
Vec3 leastOverlapNear(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                      const Vec3& start, double& overlap, const PolishSteps& steps,
                      const Vec3* otherStart) {
  Vec3 n = start;
  overlap = overlapAlong(a, poseA, b, poseB, n);
  if (otherStart) {
    const double other = overlapAlong(a, poseA, b, poseB, *otherStart);
    if (other < overlap) {
      overlap = other;
      n = *otherStart;
    }
  }
  // Bounded: each accepted move lowers the overlap, but on a nearly flat stretch (deep overlap of
  // round shapes) it may do so by round-off for a long time.
  int moves = 0;
  // The basis moves with n and the step's tangent with the step only, so each is made again only
  // when those change: most iterations of a converged search just halve the step.
  Vec3 u, v;
  tangentBasis(n, u, v);
  double stepAngle = steps.first;
  double reach = std::tan(stepAngle);
  for (; stepAngle > kFinestPolishStep && moves < kMaxMoves; ++moves) {
    bool improved = false;
    for (const Vec3& move : {u, Vec3(-u), v, Vec3(-v)}) {
      const Vec3 trial = (n + reach * move).normalized();
      const double o = overlapAlong(a, poseA, b, poseB, trial);
      if (o < overlap) {
        overlap = o;
        n = trial;
        improved = true;
        break;
      }
    }
    if (improved) {
      tangentBasis(n, u, v);
      if (steps.growth != 1.0) {
        stepAngle = std::min(steps.growth * stepAngle, kWidestPolishStep);
        reach = std::tan(stepAngle);
      }
    } else {
      stepAngle *= 0.5;
      reach = std::tan(stepAngle);
    }
  }
  return n;
}

FclContact refineNormal(const Shape& a, const Pose& poseA, const Shape& b, const Pose& poseB,
                        FclContact contact, const Vec3* hintInA) {
  // MPR's depth is good to about its tolerance while its direction can be degrees off, so a
  // direction is accepted when it explains the overlap as well as MPR's depth does.
  const double tolerance = 1e-6 + 1e-3 * std::abs(contact.depth);
  double best = std::numeric_limits<double>::infinity();
  Vec3 bestNormal = contact.normal;
  std::array<Vec3, 3> axes;
  for (int side = 0; side < 2; ++side) {
    const std::size_t count =
        side == 0 ? faceDirections(a, poseA, axes) : faceDirections(b, poseB, axes);
    for (std::size_t i = 0; i < count; ++i) {
      for (const double sign : {1.0, -1.0}) {
        const Vec3 n = sign * axes[i];
        const double overlap = overlapAlong(a, poseA, b, poseB, n);
        if (overlap < best) {
          best = overlap;
          bestNormal = n;
        }
      }
    }
  }
  if (best <= contact.depth + tolerance) {
    // Flat on a face: the face's own direction is exact.
    contact.normal = bestNormal;
    contact.depth = best;
    return contact;
  }
  // On a cone's slant, rim or apex MPR's direction is only a start: polish it (each shape's file
  // says whether it needs that; box and sphere pairs have exact answers from FCL already).
  if (needsNormalPolish(a) || needsNormalPolish(b)) {
    double overlap = 0.0;
    // The search starts with its finest steps: in a settling pile half of MPR's directions were
    // already the answer to them, and the search from 0.1 rad paid some sixty evaluations to
    // settle where it had started. A pair that moved past the cache's tolerance has moved a
    // little, so its last normal is a start as good or better.
    // Turned into the world only here: most pairs are settled by a face direction above.
    const Vec3 hint = hintInA ? Vec3(poseA.orientation * *hintInA) : Vec3::Zero();
    const Vec3 n = leastOverlapNear(a, poseA, b, poseB, contact.normal, overlap, kWarmPolish,
                                    hintInA ? &hint : nullptr);
    if (overlap <= contact.depth + tolerance) {
      contact.normal = n;
      contact.depth = overlap;
    }
  }
  return contact;
}

}  // namespace tumble::collision::detail
