#pragma once
// The collision world the engine drives once per step:
//
//   setBodyPose(...) for every moved collider, then update():
//     broadphase (kept fat-box pairs)        -> candidate pairs sorted by id
//     pair cache (a pair that hardly moved)  -> last step's points refreshed from their anchors
//     narrowphase (FCL normal and depth)     -> features clipped into <= 4 points
//
// then read manifolds(). What persists of a contact from step to step (point ids, impulses,
// events) is the caller's: a refreshed point names the point it was (ContactPoint::refreshedFrom),
// and a built one is matched by its anchors.

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "tumble/collision/aabb.h"
#include "tumble/collision/collision_state.h"
#include "tumble/collision/manifold.h"
#include "tumble/collision/shape.h"

namespace tumble::collision {

/// Most candidate pairs one update() examines: kPairBudgetPerCollider for each collider, and at
/// least kMinPairBudget. Bodies heaped at one point make n^2 / 2 pairs (50 million for 10,000
/// bodies); past the budget the rest are skipped for that update and `budget().pairsLimited`
/// says so. A settled pile has about three pairs per body, and spheres stacked in a cubic lattice
/// thirteen (the diagonal neighbours' boxes overlap too).
inline constexpr std::size_t kMinPairBudget = std::size_t{1} << 17;
/// Candidate pairs one update() may examine per collider (see kMinPairBudget).
inline constexpr std::size_t kPairBudgetPerCollider = 32;
/// Most manifolds one update() keeps (up to kMaxManifoldPoints points each):
/// kManifoldBudgetPerCollider for each collider, and at least kMinManifoldBudget. The rest are
/// dropped for that update and `budget().manifoldsLimited` says so. A settled pile has about two
/// manifolds per body, a cubic lattice of spheres three.
inline constexpr std::size_t kMinManifoldBudget = std::size_t{1} << 16;
/// Manifolds one update() may keep per collider (see kMinManifoldBudget).
inline constexpr std::size_t kManifoldBudgetPerCollider = 16;
/// The budgets of a world of `colliders` colliders.
constexpr std::size_t pairBudget(std::size_t colliders) {
  return std::max(kMinPairBudget, kPairBudgetPerCollider * colliders);
}
constexpr std::size_t manifoldBudget(std::size_t colliders) {  ///< see kMinManifoldBudget
  return std::max(kMinManifoldBudget, kManifoldBudgetPerCollider * colliders);
}

/// m: a manifold is reused, its points refreshed from their anchors, while no point of either
/// collider moved further than this relative to the other since the narrowphase built it. Also
/// at most kPairCacheAngle times the smaller collider's size and kPairCacheMarginShare times the
/// margin; docs/collision.md gives the reasons.
inline constexpr double kPairCacheDistance = 1e-4;
/// rad: the most the two colliders may have turned relative to each other for a reuse; also,
/// times the smaller collider's size, a bound on the distance.
inline constexpr double kPairCacheAngle = 0.035;
/// The share of the speculative margin a reused pair may move: a feature further than the margin
/// when the manifold was built is still further than 3/4 of it.
inline constexpr double kPairCacheMarginShare = 0.25;

/// How the last update() found its manifolds.
struct PairCacheStats {
  std::size_t reused = 0;  ///< manifolds refreshed from the previous update's
  /// Manifolds of pairs with an exact answer cheaper than the cache (two balls, a ball and a
  /// box), worked out afresh at every update.
  std::size_t closedForm = 0;
  std::size_t narrowphase = 0;  ///< candidate pairs that went through the narrowphase
  std::size_t separated = 0;    ///< candidate pairs a cheap bound showed to lie beyond the margin
  /// Candidate pairs found apart beyond the margin before that have not moved enough since to
  /// close the gap, so the narrowphase was not asked again.
  std::size_t keptApart = 0;
};

/// Whether the last update() reached a budget and so left contacts out.
struct UpdateBudget {
  bool pairsLimited = false;      ///< pairBudget() reached: some overlapping pairs unexamined
  bool manifoldsLimited = false;  ///< manifoldBudget() reached: some touching pairs dropped
};

/// Everything needed to add a collider.
struct ColliderDef {
  Shape shape = Sphere{};   ///< its geometry, sizes in m
  Pose localPose;           ///< the shape's frame in its body's frame (body origin = COM)
  Pose bodyPose;            ///< the body's initial world pose
  std::uint64_t owner = 0;  ///< the engine's body handle; pairs with the same owner are skipped
  bool isStatic = false;    ///< static-vs-static pairs are skipped
  std::uint32_t group = 1;  ///< the categories this collider belongs to (bits)
  std::uint32_t mask = kAllGroups;  ///< the categories it collides with (bits)
};

/// The nearest collider a ray met.
struct RayHit {
  ColliderId collider = 0;      ///< the collider hit
  std::uint64_t owner = 0;      ///< its owner, the engine's body handle
  Vec3 point = Vec3::Zero();    ///< m, world
  Vec3 normal = Vec3::UnitY();  ///< unit, world, outward (-direction when the ray started inside)
  double distance = 0.0;        ///< m along the normalised direction
  bool startedInside = false;   ///< the origin lies inside the collider (distance 0)
};

/// Colliders, the broadphase over them, and the persistent manifolds between them.
class CollisionWorld {
public:
  /// Throws tumble::Error naming the field on a negative or non-finite setting.
  explicit CollisionWorld(const CollisionSettings& settings = {});
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;             ///< owns FCL objects: not copyable
  CollisionWorld& operator=(const CollisionWorld&) = delete;  ///< owns FCL objects: not copyable

  /// The margin (m) in use.
  const CollisionSettings& settings() const { return settings_; }
  /// Throws tumble::Error naming the field on a negative or non-finite value.
  void setSettings(const CollisionSettings& settings);

  /// Threads update() may work on pairs with: 1 keeps it on the calling thread, 0 uses every
  /// core. The manifolds and events are the same, bit for bit, for any count. Throws
  /// tumble::Error naming `threads` outside 0 to kMaxThreads.
  void setThreads(int threads);
  /// The count last set (0: every core).
  int threads() const;

  /// Throws tumble::Error naming the field on a bad shape or pose; the world is then unchanged.
  ColliderId add(const ColliderDef& def);
  /// The collider's manifolds end at the next update(). Throws on an unknown id.
  void remove(ColliderId id);
  /// Whether `id` names a collider that was added and not removed.
  bool contains(ColliderId id) const;
  /// Colliders in the world.
  std::size_t colliderCount() const;

  /// The collider's world pose becomes bodyPose * localPose. Throws on a non-finite pose.
  void setBodyPose(ColliderId id, const Pose& bodyPose);
  /// How far the collider may move over the coming step, for the speculative margin: `travel`
  /// (m, world) its displacement, `turn` (m) how far its surface may move by rotation. A pair's
  /// margin then covers how far its two colliders may close on each other, on top of the base
  /// margin of the settings, so that contacts are found before the surfaces meet; colliders that
  /// move together keep the base margin. Kept until set again; zero for a new or imported
  /// collider. Throws tumble::Error naming the field on a non-finite value or a negative turn.
  void setSpeculativeMotion(ColliderId id, const Vec3& travel, double turn);
  /// The collider's world AABB (not inflated by the margin).
  Aabb worldAabb(ColliderId id) const;

  /// Broadphase, narrowphase and manifolds for the current poses, within
  /// pairBudget(colliderCount()) and manifoldBudget(colliderCount()).
  void update();
  /// Which budgets the last update() reached.
  const UpdateBudget& budget() const { return budget_; }
  /// How many of the last update()'s manifolds were reused rather than built.
  const PairCacheStats& pairCacheStats() const { return cacheStats_; }

  /// Sorted by (a, b).
  const std::vector<Manifold>& manifolds() const { return manifolds_; }
  /// The manifold for the pair, or null; a and b in either order.
  const Manifold* findManifold(ColliderId a, ColliderId b) const;

  /// The pairs whose margin-inflated AABBs overlap after filtering, sorted, from the last update().
  const std::vector<ContactPair>& candidatePairs() const { return candidates_; }

  /// The nearest hit within maxDistance among colliders whose group shares a bit with `mask`.
  /// Throws on a non-finite origin or a zero or non-finite direction or distance.
  std::optional<RayHit> rayCast(const Vec3& origin, const Vec3& direction, double maxDistance,
                                std::uint32_t mask = kAllGroups) const;

  /// Copies what update() and setSettings() change into `out`, reusing its capacity, so that a
  /// refused step can be undone with restoreContactState().
  void saveContactState(ContactState& out) const;
  /// Puts back a state from saveContactState(): manifolds, candidates and settings. Throws
  /// tumble::Error naming the field, world unchanged, if it is inconsistent (unsorted pairs, a
  /// collider id never issued, non-finite values).
  void restoreContactState(const ContactState& state);

  /// Starts what undoToMark() can take back: the contact state as it is now, and the settings.
  void markUndoPoint();
  /// Puts back the contact state of markUndoPoint() (manifolds, candidates, settings) by swapping
  /// back the rooms the one update() since then replaced, without a copy or a check; true. False,
  /// changing nothing, once more than one update() has run since: only one is kept. An update()
  /// that threw counts for none, since it replaces nothing until it is done.
  bool undoToMark();

  /// The whole world as values: colliders with their poses, the next id, the contact state.
  CollisionState exportState() const;
  /// Replaces the whole world with `state`, as exported; later updates continue bit for bit as
  /// they would have in the exporting world. Validates everything first: throws tumble::Error
  /// naming the field and leaves this world unchanged on bad input.
  void importState(const CollisionState& state);

private:
  struct Impl;  // colliders and the FCL-backed broadphase, kept out of this header

  CollisionSettings settings_;
  std::unique_ptr<Impl> impl_;
  std::vector<ContactPair> candidates_;
  std::vector<Manifold> manifolds_;
  UpdateBudget budget_;
  PairCacheStats cacheStats_;
};

}  // namespace tumble::collision
