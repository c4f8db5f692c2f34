#pragma once
// CollisionWorld's private parts, shared by collision_world.cpp (the per-step work) and
// collision_world_state.cpp (export, import and rollback).

#include <map>
#include <utility>
#include <vector>

#include "broadphase.h"
#include "fcl_adapter.h"
#include "pair_cache.h"
#include "tumble/collision/collision_world.h"
#include "tumble/error.h"
#include "tumble/internal/validation.h"
#include "tumble/internal/workers.h"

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
  CacheGeometry cache;  ///< the pose again, in the form the pair cache reads

  /// Sets the world pose and what follows from it.
  void place(const Pose& world) {
    worldPose = world;
    aabb = computeAabb(shape, worldPose);
    cache.place(localPose, worldPose);
  }
};

/// What update() made of one candidate pair.
enum class PairOutcome : std::uint8_t {
  Reused,     ///< the cached manifold still holds: refreshed from its anchors
  Separated,  ///< a cheap bound shows the pair apart beyond the margin: no narrowphase
  Apart,      ///< the narrowphase found no contact within the margin
  Built,      ///< the narrowphase built a manifold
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
  detail::Broadphase broadphase;
  ColliderId nextId = 1;
  std::vector<detail::Broadphase::Pair> rawPairs;
  /// The previous update's manifold storage, reused so that a pile of a thousand bodies does not
  /// reallocate (and copy) its manifolds every step.
  std::vector<Manifold> spareManifolds;
  /// Per manifold of the update in progress: whether the pair cache refreshed it.
  std::vector<bool> reusedManifolds;
  /// Per candidate pair of the update in progress: what became of it (filled out of order, in
  /// parallel, read in pair order).
  std::vector<detail::PairOutcome> pairOutcomes;
  /// The candidate pairs of the update in progress that the pair cache could not answer.
  std::vector<std::size_t> cacheMisses;
  tumble::detail::Workers workers;

  /// The shape-derived fields of a collider whose shape is set.
  static void setShapeFields(Collider& c, detail::FclShapeCache& shapes) {
    c.fcl = shapes.get(c.shape);
    c.cache.measure(c.shape);
  }

  Collider& find(ColliderId id, const char* field) {
    auto it = colliders.find(id);
    if (it == colliders.end()) {
      tumble::detail::throwField(field, id, "no such collider");
    }
    return it->second;
  }

  /// Registers `c`, already in `colliders` (whose nodes do not move), with the broadphase.
  void addProxy(ColliderId id, const Collider& c, double margin) {
    broadphase.add(id, &c, {c.owner, c.isStatic, c.group, c.mask}, broadphaseBox(c, margin));
  }

  /// Each box grows by half the margin, so boxes overlap exactly when their gap is <= margin.
  static Aabb broadphaseBox(const Collider& c, double margin) {
    return c.aabb.inflated(0.5 * margin);
  }
};

}  // namespace tumble::collision
