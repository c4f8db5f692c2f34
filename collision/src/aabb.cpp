#include "tumble/collision/aabb.h"

#include "ray_slabs.h"
#include "shapes/shape_dispatch.h"

namespace tumble::collision {

Aabb computeAabb(const Shape& shape, const Pose& pose) {
  return visitShape(shape,
                    [&](const auto& s) { return detail::KindOf<decltype(s)>::aabb(s, pose); });
}

bool rayHitsAabb(const Aabb& box, const Vec3& origin, const Vec3& direction, double maxDistance) {
  detail::SlabRange range{0.0, maxDistance};
  return detail::clipToSlabs(box.min, box.max, origin, direction, range);
}

}  // namespace tumble::collision
