#pragma once
// What persists of the contacts from step to step, on the dynamics' side: each point's identity
// and the solver's accumulated impulses (which warm start the next step), and the begin, persist
// and end events. The collision world finds the manifolds afresh at each update (or refreshes
// them from its pair cache); this cache carries what the last step learnt onto them.
//
//   update(manifolds)   -> one memory per manifold, in the same order:
//     a refreshed point   -> the memory of the point it was (ContactPoint::refreshedFrom)
//     a built point       -> matched by its anchors in the bodies' frames, or new
//     a pair not seen     -> a begin event; a pair gone -> an end event
//
// Two rooms, as the collision world keeps two for its manifolds: an update fills the spare one
// and swaps, so a refused step is undone by swapping back.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tumble/collision/collision_state.h"
#include "tumble/collision/manifold.h"
#include "tumble/math.h"

namespace tumble {

/// m: a point the narrowphase found takes over an old point's id and impulses when both its
/// anchors lie this close to the old point's (in the body frames).
inline constexpr double kContactMatchDistance = 0.02;
/// rad: points are matched only while the manifold normal turned less than this since the last
/// update.
inline constexpr double kContactMatchAngle = 0.2;

/// What persists of one contact point.
struct PointMemory {
  Vec3 localA = Vec3::Zero();  ///< m, the point on A's surface in A's body frame, as last found
  Vec3 localB = Vec3::Zero();  ///< m, the point on B's surface in B's body frame, as last found
  std::uint32_t id = 0;        ///< stable while the point persists; unique within its manifold
  std::uint32_t age = 0;       ///< updates this point has been carried in a row (0 = new)
  // Accumulated impulses the solver writes back after a step and reads to warm start the next.
  double normalImpulse = 0.0;              ///< N s, along the manifold normal
  std::array<double, 2> tangentImpulse{};  ///< N s, along tangent1 and tangent2
  /// m, along tangent1 and tangent2: how far the two surfaces have slipped at the point while
  /// its friction held (zero once it slides), for the solver to pull back.
  std::array<double, 2> drift{};
};

/// What persists of one manifold: the memory of each of its points, in the manifold's order.
struct ManifoldMemory {
  collision::ColliderId a = 0;  ///< the lower collider id of the pair
  collision::ColliderId b = 0;  ///< the higher collider id of the pair
  std::uint64_t ownerA = 0;     ///< the engine's body handle of a
  std::uint64_t ownerB = 0;     ///< the engine's body handle of b
  /// unit, world: the manifold's normal and tangents, which the tangent impulses are along
  Vec3 normal = Vec3::UnitY();
  Vec3 tangent1 = Vec3::UnitZ();                                    ///< unit, world
  Vec3 tangent2 = Vec3::UnitX();                                    ///< unit, world
  std::array<PointMemory, collision::kMaxManifoldPoints> points{};  ///< the first pointCount
  std::size_t pointCount = 0;                                       ///< the manifold's point count

  /// The points in use, writable (the solver stores impulses in them).
  std::span<PointMemory> contacts() { return {points.data(), pointCount}; }
  /// The points in use.
  std::span<const PointMemory> contacts() const { return {points.data(), pointCount}; }
};

/// The cache's state as values, for a step in pieces to undo and a snapshot to keep.
struct ContactCacheState {
  std::vector<ManifoldMemory> memories;               ///< as ContactCache::memories()
  std::vector<collision::ContactPair> beginEvents;    ///< as ContactCache::beginEvents()
  std::vector<collision::ContactPair> persistEvents;  ///< as ContactCache::persistEvents()
  std::vector<collision::ContactPair> endEvents;      ///< as ContactCache::endEvents()
};

/// The persistent part of the contacts, beside a collision world's manifolds.
class ContactCache {
public:
  /// Carries the memories of the last update onto `manifolds` (sorted by (a, b), as the
  /// collision world gives them) and records the events.
  void update(std::span<const collision::Manifold> manifolds);

  /// One per manifold of the last update, in its order.
  std::span<const ManifoldMemory> memories() const { return memories_; }
  /// The same, for the solver to store its impulses in.
  std::span<ManifoldMemory> memories() { return memories_; }

  /// Pairs whose manifold started in the last update, sorted.
  const std::vector<collision::ContactPair>& beginEvents() const { return begin_; }
  /// Pairs whose manifold went on through the last update, sorted.
  const std::vector<collision::ContactPair>& persistEvents() const { return persist_; }
  /// Pairs whose manifold ended in the last update (separated or removed), sorted.
  const std::vector<collision::ContactPair>& endEvents() const { return end_; }

  /// Starts what undoToMark() can take back.
  void markUndoPoint() { updatesSinceMark_ = 0; }
  /// Puts back the state of markUndoPoint() by swapping back the rooms the one update since
  /// replaced; true. False, changing nothing, once more than one update has run since.
  bool undoToMark();

  /// Copies the state into `out`, reusing its capacity.
  void save(ContactCacheState& out) const;
  /// Puts back a saved state as it is; the caller checks it (validate) first.
  void restore(const ContactCacheState& state);

private:
  static constexpr int kNothingToUndo = 2;
  std::vector<ManifoldMemory> memories_, spareMemories_;
  std::vector<collision::ContactPair> begin_, persist_, end_, spareBegin_, sparePersist_, spareEnd_;
  int updatesSinceMark_ = 0;
};

/// Throws tumble::Error naming the field ("contacts.manifolds[3].points[1].normal_impulse") for
/// a state that does not fit `manifolds` (count, pairs, owners, point counts, anchors) or holds a
/// negative normal impulse, a non-finite value, a point id used twice in one manifold or an
/// unsorted event list.
void validate(const ContactCacheState& state, std::span<const collision::Manifold> manifolds);

}  // namespace tumble
