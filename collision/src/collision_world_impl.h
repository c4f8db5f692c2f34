#pragma once
// CollisionWorld's private parts, shared by collision_world.cpp (the per-step work) and
// collision_world_state.cpp (export, import and rollback).

#include <map>
#include <utility>
#include <vector>

#include "fcl_adapter.h"
#include "pair_cache.h"
#include "tumble/collision/collision_world.h"
#include "tumble/error.h"
#include "tumble/internal/validation.h"

namespace tumble::collision {
namespace detail {

struct Collider {
  Shape shape;
  Pose localPose;
  Pose worldPose;
  Aabb aabb;
  std::uint64_t owner = 0;
  bool isStatic = false;
  std::uint32_t group = 1;
  std::uint32_t mask = kAllGroups;
  FclShapePtr fcl;
  double reach = 0.0;  ///< m, shapeReach(shape), for the pair cache
  double size = 0.0;   ///< m, shapeSize(shape), for the pair cache

  CacheGeometry cacheGeometry() const { return {localPose, worldPose, reach, size}; }
};

inline void checkSettings(const CollisionSettings& s) {
  requireNonNegative(s.speculativeMargin, "settings.speculative_margin");
  requireNonNegative(s.matchDistance, "settings.match_distance");
  requireNonNegative(s.matchAngle, "settings.match_angle");
}

}  // namespace detail

struct CollisionWorld::Impl {
  using Collider = detail::Collider;

  std::map<ColliderId, Collider> colliders;  // ordered, so every walk over it is deterministic
  detail::FclShapeCache shapes;
  detail::FclBroadphase broadphase;
  ColliderId nextId = 1;
  std::vector<std::pair<ColliderId, ColliderId>> rawPairs;
  /// The previous update's manifold storage, reused so that a pile of a thousand bodies does not
  /// reallocate (and copy) its manifolds every step.
  std::vector<Manifold> spareManifolds;

  /// The shape-derived fields of a collider whose shape is set.
  static void setShapeFields(Collider& c, detail::FclShapeCache& shapes) {
    c.fcl = shapes.get(c.shape);
    c.reach = detail::shapeReach(c.shape);
    c.size = detail::shapeSize(c.shape);
  }

  Collider& find(ColliderId id, const char* field) {
    auto it = colliders.find(id);
    if (it == colliders.end()) {
      tumble::detail::throwField(field, id, "no such collider");
    }
    return it->second;
  }

  /// Each box grows by half the margin, so boxes overlap exactly when their gap is <= margin.
  static Aabb broadphaseBox(const Collider& c, double margin) {
    return c.aabb.inflated(0.5 * margin);
  }
};

}  // namespace tumble::collision
