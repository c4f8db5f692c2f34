#pragma once
// The slab test: where a ray runs inside an axis-aligned box. The broadphase boxes' ray test and
// the box shape's exact ray cast both use it.

#include <algorithm>
#include <utility>

#include "tumble/math.h"

namespace tumble::collision::detail {

/// The stretch [enter, leave] of a ray's parameter t, and the face the ray enters through.
struct SlabRange {
  double enter = 0.0;
  double leave = 0.0;
  int enterAxis = 0;       ///< the axis of the face at `enter` (0 while no slab has moved it)
  double enterSign = 1.0;  ///< that face's outward normal along enterAxis, -1 or +1
};

/// Narrows `range` to where `origin + t * direction` lies between the faces of the box [lo, hi];
/// false when nothing of it is left. A ray parallel to an axis misses unless the origin lies
/// between that axis's faces.
inline bool clipToSlabs(const Vec3& lo, const Vec3& hi, const Vec3& origin, const Vec3& direction,
                        SlabRange& range) {
  for (int i = 0; i < 3; ++i) {
    if (direction[i] == 0.0) {
      if (origin[i] < lo[i] || origin[i] > hi[i]) {
        return false;
      }
      continue;
    }
    double t1 = (lo[i] - origin[i]) / direction[i];
    double t2 = (hi[i] - origin[i]) / direction[i];
    double sign = -1.0;  // entering through the lo face when moving along +direction
    if (t1 > t2) {
      std::swap(t1, t2);
      sign = 1.0;
    }
    if (t1 > range.enter) {
      range.enter = t1;
      range.enterAxis = i;
      range.enterSign = sign;
    }
    range.leave = std::min(range.leave, t2);
    if (range.enter > range.leave) {
      return false;
    }
  }
  return true;
}

}  // namespace tumble::collision::detail
