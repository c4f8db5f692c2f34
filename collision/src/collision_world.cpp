#include "tumble/collision/collision_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "collision_world_impl.h"
#include "fcl_adapter.h"
#include "narrow_phase_detail.h"
#include "separation_bound.h"
#include "tumble/collision/ray_cast.h"
#include "tumble/error.h"
#include "tumble/internal/assert.h"
#include "tumble/internal/capacity.h"
#include "tumble/internal/validation.h"

namespace tumble::collision {

using detail::checkSettings;
using detail::Collider;
using detail::PairOutcome;

namespace {

// Narrowphase pairs per parallel task: each costs a few microseconds, so a task of this many
// outweighs handing it to a thread. Reused pairs (about 0.1 us each) stay on the calling thread.
constexpr std::size_t kPairsPerTask = 16;

// Whether a cheap bound shows the pair apart beyond its margin, so that it needs neither the
// narrowphase nor a manifold's room.
bool clearlyApart(const detail::Broadphase::Pair& pair, double margin) {
  const Collider& ca = *pair.colliderA;
  const Collider& cb = *pair.colliderB;
  return detail::separationLowerBound(ca.shape, ca.worldPose, cb.shape, cb.worldPose) >
         margin + detail::kSeparationSlack;
}

// The narrowphase's anchors are in the shapes' frames; the solver wants the bodies'.
void anchorInBodies(const Collider& ca, const Collider& cb, Manifold& m) {
  for (ContactPoint& p : m.contacts()) {
    if (!ca.centred) p.localA = ca.localPose.transformPoint(p.localA);
    if (!cb.centred) p.localB = cb.localPose.transformPoint(p.localB);
  }
}

detail::PlacedSolid placed(const Collider& c) {
  return {c.solid, c.solidSize, &c.cache.worldPose.position, &c.cache.worldRotation};
}

// One candidate pair's manifold from the narrowphase, built in `out`; `apartBy` gets a lower
// bound on the gap when the narrowphase found the pair certainly apart beyond the margin, else
// NaN. Reads only the pair and writes only its outputs, so pairs may run in any order.
PairOutcome buildPair(const detail::Broadphase::Pair& pair, double margin, const Manifold* last,
                      Manifold& out, double& apartBy) {
  apartBy = std::numeric_limits<double>::quiet_NaN();
  const Collider& ca = *pair.colliderA;
  const Collider& cb = *pair.colliderB;
  // The normal of the pair's last build, in A's frame, as a start for the normal's polish.
  const Vec3* hintInA = last && last->build.valid ? &last->build.normalInA : nullptr;
  if (!detail::collideChecked(ca.shape, *ca.fcl, ca.worldPose, cb.shape, *cb.fcl, cb.worldPose,
                              margin, out, &apartBy, hintInA)) {
    return PairOutcome::Apart;
  }
  out.a = pair.a;
  out.b = pair.b;
  out.ownerA = ca.owner;
  out.ownerB = cb.owner;
  anchorInBodies(ca, cb, out);
  detail::recordBuild(out, ca.worldPose, cb.worldPose, margin);
  return PairOutcome::Built;
}

}  // namespace

CollisionWorld::CollisionWorld(const CollisionSettings& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  checkSettings(settings);
  impl_->markedSettings = settings;
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::setSettings(const CollisionSettings& settings) {
  checkSettings(settings);
  const bool marginChanged = settings.speculativeMargin != settings_.speculativeMargin;
  settings_ = settings;
  if (marginChanged) {
    // Cheap: a box that stays inside its fat box leaves the broadphase's pairs as they are.
    for (const auto& [id, c] : impl_->colliders) {
      impl_->broadphase.move(c.proxy, Impl::broadphaseBox(c, settings_.speculativeMargin),
                             c.travel);
    }
  }
}

void CollisionWorld::setThreads(int threads) { impl_->workers.setThreads(threads); }

int CollisionWorld::threads() const { return impl_->workers.threads(); }

std::size_t CollisionWorld::colliderCount() const { return impl_->colliders.size(); }

bool CollisionWorld::contains(ColliderId id) const { return impl_->byId.contains(id); }

ColliderId CollisionWorld::add(const ColliderDef& def) {
  // Ids are never reused: past the largest the counter would wrap to 0, then to live ids.
  if (impl_->nextId == std::numeric_limits<ColliderId>::max()) {
    tumble::detail::throwField("collider id", impl_->nextId, "every collider id has been issued");
  }
  validate(def.shape, "collider.shape");
  Collider c;
  c.shape = def.shape;
  c.localPose = detail::checkedPose(def.localPose, "collider.local_pose");
  const Pose body = detail::checkedPose(def.bodyPose, "collider.body_pose");
  c.place(body * c.localPose);
  c.owner = def.owner;
  c.isStatic = def.isStatic;
  c.group = def.group;
  c.mask = def.mask;
  Impl::setShapeFields(c, impl_->shapes);
  const ColliderId id = impl_->nextId;
  const auto it = impl_->colliders.emplace(id, std::move(c)).first;
  try {
    impl_->addProxy(id, it->second, settings_.speculativeMargin);
  } catch (...) {
    impl_->colliders.erase(it);
    throw;
  }
  ++impl_->nextId;
  return id;
}

void CollisionWorld::remove(ColliderId id) {
  impl_->broadphase.remove(impl_->find(id, "collider").proxy);
  impl_->byId.erase(id);
  impl_->colliders.erase(id);
}

void CollisionWorld::setSpeculativeMotion(ColliderId id, const Vec3& travel, double turn) {
  Collider& c = impl_->find(id, "collider");
  detail::requireFinite(travel, "travel");
  detail::requireFinite(turn, "turn");
  detail::requireNonNegative(turn, "turn");
  c.travel = travel;
  c.turn = turn;
  impl_->broadphase.move(c.proxy, Impl::broadphaseBox(c, settings_.speculativeMargin), c.travel);
}

void CollisionWorld::setBodyPose(ColliderId id, const Pose& bodyPose) {
  Collider& c = impl_->find(id, "collider");
  const Pose body = detail::checkedPose(bodyPose, "body_pose");
  c.place(body * c.localPose);
  impl_->broadphase.move(c.proxy, Impl::broadphaseBox(c, settings_.speculativeMargin), c.travel);
}

Aabb CollisionWorld::worldAabb(ColliderId id) const { return impl_->find(id, "collider").aabb; }

const Manifold* CollisionWorld::findManifold(ColliderId a, ColliderId b) const {
  if (b < a) {
    std::swap(a, b);
  }
  auto it = std::lower_bound(manifolds_.begin(), manifolds_.end(), std::pair{a, b},
                             [](const Manifold& m, const std::pair<ColliderId, ColliderId>& key) {
                               return std::pair{m.a, m.b} < key;
                             });
  return it != manifolds_.end() && it->a == a && it->b == b ? &*it : nullptr;
}

void CollisionWorld::update() {
  Impl& impl = *impl_;
  budget_ = {};
  // Sorted by (a, b) and filtered by owner, static and groups already.
  budget_.pairsLimited = impl.broadphase.pairs(pairBudget(impl.colliders.size()), impl.rawPairs);
  const std::size_t manifoldLimit = manifoldBudget(impl.colliders.size());

  // Each pair's manifold is worked out on its own, into its own slot of the new manifolds, and
  // the slots are closed up in pair order afterwards, so the result cannot depend on the threads.
  // The cache's refreshes come first, on this thread; the pairs it cannot answer go to the
  // narrowphase, in parallel when there are threads. Every manifold is refreshed or built where
  // it will stay (or one closing-up move before it), so a pile that rebuilds thousands of
  // manifolds a step copies each once at most, and keeps two buffers of them, not four.
  std::vector<Manifold>& fresh = impl.spareManifolds;
  std::vector<PairOutcome>& outcomes = impl.pairOutcomes;
  std::vector<Impl::CacheMiss>& misses = impl.cacheMisses;
  std::vector<std::uint32_t>& slots = impl.pairSlots;
  std::vector<double>& gaps = impl.missGaps;
  const std::size_t pairCount = impl.rawPairs.size();
  outcomes.resize(pairCount);
  slots.resize(pairCount);
  misses.clear();
  const double base = settings_.speculativeMargin;
  std::size_t used = 0;  // slots of fresh handed out
  // Room for a manifold per pair, reserved but not touched: a pile being poured would otherwise
  // reallocate it (and copy it, and fault in every page of the new block) at every doubling.
  ::tumble::detail::reserveGrowing(fresh, pairCount);
  const auto slotFor = [&] {
    // One element at a time: growing to the capacity would construct every manifold of the room
    // anew each step, hundreds of megabytes in a 100,000-body pile.
    if (fresh.size() <= used) fresh.emplace_back();
    return used;
  };
  std::size_t old = 0;       // manifolds_ is sorted by (a, b) as rawPairs is: one merge walk
  std::size_t oldApart = 0;  // and so is apartPairs
  const std::vector<detail::ApartPair>& apart = impl.apartPairs;
  for (std::size_t i = 0; i < pairCount; ++i) {
    const detail::Broadphase::Pair& pair = impl.rawPairs[i];
    // The merge walks here and below rely on the broadphase's order.
    TUMBLE_ASSERT(i == 0 || std::pair{impl.rawPairs[i - 1].a, impl.rawPairs[i - 1].b} <
                                std::pair{pair.a, pair.b});
    while (old < manifolds_.size() &&
           std::pair{manifolds_[old].a, manifolds_[old].b} < std::pair{pair.a, pair.b}) {
      ++old;
    }
    const bool known =
        old < manifolds_.size() && manifolds_[old].a == pair.a && manifolds_[old].b == pair.b;
    while (oldApart < apart.size() &&
           std::pair{apart[oldApart].a, apart[oldApart].b} < std::pair{pair.a, pair.b}) {
      ++oldApart;
    }
    const bool knownApart =
        oldApart < apart.size() && apart[oldApart].a == pair.a && apart[oldApart].b == pair.b;
    const Collider& ca = *pair.colliderA;
    const Collider& cb = *pair.colliderB;
    const double margin = detail::pairMargin(ca, cb, base);
    if (detail::hasClosedForm(ca.solid, cb.solid)) {
      // Exact, and cheaper than asking the cache whether a stored answer still holds.
      Manifold& m = fresh[slotFor()];
      const Manifold* last = known ? &manifolds_[old] : nullptr;
      const detail::ClosedFormAnswer answer =
          detail::closedFormContact(placed(ca), placed(cb), margin, m, nullptr, last);
      if (answer == detail::ClosedFormAnswer::Apart) {
        outcomes[i] = PairOutcome::Separated;  // its slot is handed out again
        continue;
      }
      if (answer == detail::ClosedFormAnswer::Touching) {
        m.a = pair.a;
        m.b = pair.b;
        m.ownerA = ca.owner;
        m.ownerB = cb.owner;
        m.build = ManifoldBuild{};  // nothing to reuse
        anchorInBodies(ca, cb, m);
        // A pair with a closed form touches at one point, which continues the one it had.
        if (last && last->pointCount == 1) m.points[0].refreshedFrom = 0;
        outcomes[i] = PairOutcome::ClosedForm;
        slots[i] = static_cast<std::uint32_t>(used++);
        continue;
      }
    }
    if (known && detail::refreshFromCache(manifolds_[old], pair.colliderA->cache,
                                          pair.colliderB->cache, margin, fresh[slotFor()])) {
      outcomes[i] = PairOutcome::Reused;
      slots[i] = static_cast<std::uint32_t>(used++);
    } else if (knownApart && detail::stillApart(apart[oldApart], pair.colliderA->cache,
                                                pair.colliderB->cache, margin)) {
      outcomes[i] = PairOutcome::KeptApart;
      slots[i] = static_cast<std::uint32_t>(oldApart);
    } else if (clearlyApart(pair, margin)) {
      outcomes[i] = PairOutcome::Separated;
    } else {
      slots[i] = static_cast<std::uint32_t>(slotFor());
      ++used;
      misses.push_back({i, margin, known ? &manifolds_[old] : nullptr});
    }
  }
  gaps.resize(used);
  impl.workers.forEachRange(misses.size(), kPairsPerTask, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const auto [i, margin, last] = misses[k];
      outcomes[i] = buildPair(impl.rawPairs[i], margin, last, fresh[slots[i]], gaps[slots[i]]);
    }
  });

  // The pairs lying apart with a known gap, for the next update: an entry kept stays as it was
  // measured, so the motion it allows is counted from then.
  std::vector<detail::ApartPair>& apartNow = impl.spareApartPairs;
  apartNow.clear();
  for (std::size_t i = 0; i < pairCount; ++i) {
    if (outcomes[i] == PairOutcome::KeptApart) {
      apartNow.push_back(apart[slots[i]]);
    } else if (outcomes[i] == PairOutcome::Apart && std::isfinite(gaps[slots[i]])) {
      const detail::Broadphase::Pair& pair = impl.rawPairs[i];
      apartNow.push_back(detail::recordApart(pair.a, pair.b, pair.colliderA->worldPose,
                                             pair.colliderB->worldPose, gaps[slots[i]]));
    }
  }

  // Everything the update replaces is built aside and swapped in at the end, so that the state it
  // replaced stays whole for undoToMark() and an exception leaves the world as it was.
  std::vector<ContactPair>& candidates = impl.spareCandidates;
  candidates.clear();
  cacheStats_ = {};
  std::size_t kept = 0;  // manifolds closed up at the front of fresh
  for (std::size_t i = 0; i < pairCount; ++i) {
    if (kept == manifoldLimit) {
      budget_.manifoldsLimited = true;
      break;
    }
    const detail::Broadphase::Pair& pair = impl.rawPairs[i];
    candidates.push_back({pair.a, pair.b, pair.colliderA->owner, pair.colliderB->owner});
    const PairOutcome outcome = outcomes[i];
    if (outcome == PairOutcome::Reused) ++cacheStats_.reused;
    if (outcome == PairOutcome::ClosedForm) ++cacheStats_.closedForm;
    if (outcome == PairOutcome::Separated) ++cacheStats_.separated;
    if (outcome == PairOutcome::KeptApart) ++cacheStats_.keptApart;
    if (outcome == PairOutcome::Built || outcome == PairOutcome::Apart) ++cacheStats_.narrowphase;
    if (outcome != PairOutcome::Reused && outcome != PairOutcome::ClosedForm &&
        outcome != PairOutcome::Built) {
      continue;
    }
    // Slots were handed out in pair order, so a manifold only ever moves towards the front.
    if (slots[i] != kept) fresh[kept] = fresh[slots[i]];
    TUMBLE_ASSERT(fresh[kept].pointCount <= kMaxManifoldPoints);
    ++kept;
  }
  fresh.resize(kept);

  std::swap(manifolds_, fresh);
  candidates_.swap(candidates);
  impl.apartPairs.swap(apartNow);
  impl.updatesSinceMark = std::min(impl.updatesSinceMark + 1, Impl::kNothingToUndo);
}

void CollisionWorld::markUndoPoint() {
  impl_->updatesSinceMark = 0;
  impl_->markedSettings = settings_;
}

bool CollisionWorld::undoToMark() {
  Impl& impl = *impl_;
  if (impl.updatesSinceMark >= Impl::kNothingToUndo) return false;
  if (impl.updatesSinceMark == 1) {
    // The state the update replaced is still whole in its spare rooms.
    std::swap(manifolds_, impl.spareManifolds);
    candidates_.swap(impl.spareCandidates);
  }
  impl.updatesSinceMark = 0;
  if (settings_ != impl.markedSettings) setSettings(impl.markedSettings);
  return true;
}

std::optional<RayHit> CollisionWorld::rayCast(const Vec3& origin, const Vec3& direction,
                                              double maxDistance, std::uint32_t mask) const {
  detail::requireFinite(origin, "origin");
  detail::requireFinite(direction, "direction");
  detail::requirePositive(direction.norm(), "|direction|");
  detail::requireNonNegative(maxDistance, "max_distance");
  const Vec3 unit = direction.normalized();
  std::optional<RayHit> nearest;
  for (const auto& [id, c] : impl_->colliders) {
    if ((c.group & mask) == 0 || !rayHitsAabb(c.aabb, origin, unit, maxDistance)) {
      continue;
    }
    const std::optional<ShapeRayHit> hit =
        collision::rayCast(c.shape, c.worldPose, origin, unit, maxDistance);
    // Strictly nearer only: on a tie the lower id, met first, stays.
    if (hit && (!nearest || hit->distance < nearest->distance)) {
      nearest = RayHit{id, c.owner, hit->point, hit->normal, hit->distance, hit->startedInside};
    }
  }
  return nearest;
}

}  // namespace tumble::collision
