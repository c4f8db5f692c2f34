#pragma once
// CollisionWorld's private parts, shared by collision_world.cpp (the per-step work) and
// collision_world_state.cpp (export, import and rollback).

#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "broadphase.h"
#include "closed_form.h"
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
  /// The shape as the closed forms read it (closed_form.h), and whether the shape's frame is the
  /// body's, so that its anchors need no turning into the body's frame.
  Solid solid = Solid::Other;
  Vec3 solidSize = Vec3::Zero();
  bool centred = true;
  std::uint32_t proxy = 0;  ///< its slot in the broadphase
  /// m: how far the collider may travel over the coming step (a straight displacement) and how
  /// far its surface may move by turning, as the engine last declared them (setSpeculativeMotion).
  Vec3 travel = Vec3::Zero();
  double turn = 0.0;

  /// m: how far any point of the collider may move over the coming step.
  double reach() const { return travel.norm() + turn; }

  /// Sets the world pose and what follows from it.
  void place(const Pose& world) {
    worldPose = world;
    aabb = computeAabb(shape, worldPose);
    cache.place(localPose, worldPose);
  }
};

/// What update() made of one candidate pair.
enum class PairOutcome : std::uint8_t {
  Reused,      ///< the cached manifold still holds: refreshed from its anchors
  ClosedForm,  ///< a pair with a closed form (closed_form.h), answered exactly and touching
  /// A cheap bound (or a closed form) shows the pair apart beyond the margin: no narrowphase.
  Separated,
  KeptApart,  ///< found apart before and has not moved enough to close the gap: no narrowphase
  Apart,      ///< the narrowphase found no contact within the margin
  Built,      ///< the narrowphase built a manifold
};

/// A pair's speculative margin (m): the base margin's half plus how far the two colliders may
/// close on each other over the step (their relative travel and both turns), rounded up to the
/// ladder base * 1.25^k. Pairs that travel together (a falling pile) keep the base margin however
/// fast they fall; a fast pair gets a margin that covers its own closing only. The ladder keeps a
/// pair's margin the same from step to step while its motion changes a little, which the pair
/// cache needs (a manifold is reused only under the margin it was built with).
inline double pairMargin(const Collider& a, const Collider& b, double base) {
  const double needed = 0.5 * base + (b.travel - a.travel).norm() + a.turn + b.turn;
  double margin = base;
  while (margin < needed) margin *= 1.25;
  return margin;
}

inline void checkSettings(const CollisionSettings& s) {
  requireNonNegative(s.speculativeMargin, "settings.speculative_margin");
}

}  // namespace detail

struct CollisionWorld::Impl {
  using Collider = detail::Collider;

  std::map<ColliderId, Collider> colliders;  // ordered, so every walk over it is deterministic
  /// The same colliders by id, for the per-step lookups (a pose and a motion per body and step):
  /// a walk down the tree cost more than what the lookup was for. Looked up only, never walked.
  std::unordered_map<ColliderId, Collider*> byId;
  detail::FclShapeCache shapes;
  detail::Broadphase broadphase;
  ColliderId nextId = 1;
  std::vector<detail::Broadphase::Pair> rawPairs;
  /// The previous update's manifold storage, reused so that a pile of a thousand bodies does not
  /// reallocate (and copy) its manifolds every step.
  std::vector<Manifold> spareManifolds;
  /// Per candidate pair of the update in progress: what became of it (filled out of order, in
  /// parallel, read in pair order).
  std::vector<detail::PairOutcome> pairOutcomes;
  /// The candidate pairs of the update in progress that the pair cache could not answer, each
  /// with its margin and its last manifold.
  struct CacheMiss {
    std::size_t pair;
    double margin;
    /// The pair's manifold of the last update, if it had one.
    const Manifold* last;
  };
  std::vector<CacheMiss> cacheMisses;
  /// Per candidate pair of the update in progress: its slot in spareManifolds, or in apartPairs
  /// for a pair kept apart.
  std::vector<std::uint32_t> pairSlots;
  /// Per slot of spareManifolds in the update in progress, for a cache miss: a lower bound on the
  /// gap if the narrowphase found the pair certainly apart beyond the margin, else NaN.
  std::vector<double> missGaps;
  /// The candidate pairs of the last update that lay apart with a measured gap, sorted by (a, b);
  /// and the room the update in progress fills in their place. Not part of the contact state:
  /// an entry only ever skips a narrowphase that would have found the same (detail::stillApart).
  std::vector<detail::ApartPair> apartPairs, spareApartPairs;
  /// The candidates an update builds aside; after it, the ones it replaced.
  std::vector<ContactPair> spareCandidates;
  /// Updates since markUndoPoint() (kNothingToUndo once the state was replaced otherwise), and
  /// the settings then.
  static constexpr int kNothingToUndo = 2;
  int updatesSinceMark = 0;
  CollisionSettings markedSettings;
  tumble::detail::Workers workers;

  /// The fields that follow from the shape and the local pose of a collider whose shape and
  /// local pose are set.
  static void setShapeFields(Collider& c, detail::FclShapeCache& shapes) {
    c.fcl = shapes.get(c.shape);
    c.cache.measure(c.shape);
    detail::describeSolid(c.shape, c.solid, c.solidSize);
    c.centred = c.localPose.position == Vec3::Zero() &&
                c.localPose.orientation.coeffs() == Quat::Identity().coeffs();
  }

  Collider& find(ColliderId id, const char* field) {
    auto it = byId.find(id);
    if (it == byId.end()) {
      tumble::detail::throwField(field, id, "no such collider");
    }
    return *it->second;
  }
  const Collider& find(ColliderId id, const char* field) const {
    return const_cast<Impl&>(*this).find(id, field);
  }

  /// Registers `c`, already in `colliders` (whose nodes do not move), by id and with the
  /// broadphase; on an exception, with neither.
  void addProxy(ColliderId id, Collider& c, double margin) {
    byId.emplace(id, &c);
    try {
      c.proxy =
          broadphase.add(id, &c, {c.owner, c.isStatic, c.group, c.mask}, broadphaseBox(c, margin));
    } catch (...) {
      byId.erase(id);
      throw;
    }
  }

  /// Each box grows by half the margin and by its collider's reach, so two boxes overlap exactly
  /// when their gap is at most the margin plus both reaches, which bounds any pair's margin
  /// (pairMargin) before it is rounded up.
  static Aabb broadphaseBox(const Collider& c, double margin) {
    return c.aabb.inflated(0.5 * margin + c.reach());
  }
};

}  // namespace tumble::collision
