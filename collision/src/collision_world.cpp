#include "tumble/collision/collision_world.h"

#include <algorithm>
#include <limits>
#include <map>
#include <string>

#include "collision_world_impl.h"
#include "fcl_adapter.h"
#include "manifold_match.h"
#include "narrow_phase_detail.h"
#include "separation_bound.h"
#include "tumble/collision/ray_cast.h"
#include "tumble/error.h"
#include "tumble/internal/validation.h"

namespace tumble::collision {

using detail::checkSettings;
using detail::Collider;

CollisionWorld::CollisionWorld(const CollisionSettings& settings)
    : m_settings(settings), m_impl(std::make_unique<Impl>()) {
  checkSettings(settings);
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::setSettings(const CollisionSettings& settings) {
  checkSettings(settings);
  const bool marginChanged = settings.speculativeMargin != m_settings.speculativeMargin;
  m_settings = settings;
  if (marginChanged) {
    // Cheap: a box that stays inside its fat box leaves the broadphase's pairs as they are.
    for (const auto& [id, c] : m_impl->colliders) {
      m_impl->broadphase.move(id, Impl::broadphaseBox(c, m_settings.speculativeMargin));
    }
  }
}

std::size_t CollisionWorld::colliderCount() const { return m_impl->colliders.size(); }

bool CollisionWorld::contains(ColliderId id) const { return m_impl->colliders.contains(id); }

ColliderId CollisionWorld::add(const ColliderDef& def) {
  // Ids are never reused: past the largest the counter would wrap to 0, then to live ids.
  if (m_impl->nextId == std::numeric_limits<ColliderId>::max()) {
    tumble::detail::throwField("collider id", m_impl->nextId, "every collider id has been issued");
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
  Impl::setShapeFields(c, m_impl->shapes);
  const ColliderId id = m_impl->nextId;
  const auto it = m_impl->colliders.emplace(id, std::move(c)).first;
  try {
    m_impl->addProxy(id, it->second, m_settings.speculativeMargin);
  } catch (...) {
    m_impl->colliders.erase(it);
    throw;
  }
  ++m_impl->nextId;
  return id;
}

void CollisionWorld::remove(ColliderId id) {
  m_impl->find(id, "collider");
  m_impl->broadphase.remove(id);
  m_impl->colliders.erase(id);
}

void CollisionWorld::setBodyPose(ColliderId id, const Pose& bodyPose) {
  Collider& c = m_impl->find(id, "collider");
  const Pose body = detail::checkedPose(bodyPose, "body_pose");
  c.place(body * c.localPose);
  m_impl->broadphase.move(id, Impl::broadphaseBox(c, m_settings.speculativeMargin));
}

Aabb CollisionWorld::worldAabb(ColliderId id) const {
  auto it = m_impl->colliders.find(id);
  if (it == m_impl->colliders.end()) {
    tumble::detail::throwField("collider", id, "no such collider");
  }
  return it->second.aabb;
}

Manifold* CollisionWorld::findManifold(ColliderId a, ColliderId b) {
  if (b < a) {
    std::swap(a, b);
  }
  auto it = std::lower_bound(m_manifolds.begin(), m_manifolds.end(), std::pair{a, b},
                             [](const Manifold& m, const std::pair<ColliderId, ColliderId>& key) {
                               return std::pair{m.a, m.b} < key;
                             });
  return it != m_manifolds.end() && it->a == a && it->b == b ? &*it : nullptr;
}

void CollisionWorld::update() {
  Impl& impl = *m_impl;
  m_budget = {};
  // Sorted by (a, b) and filtered by owner, static and groups already.
  m_budget.pairsLimited = impl.broadphase.pairs(kMaxCandidatePairs, impl.rawPairs);

  m_candidates.clear();
  m_cacheStats = {};
  std::vector<Manifold>& fresh = impl.spareManifolds;
  fresh.clear();
  fresh.reserve(impl.rawPairs.size());  // every manifold comes from one candidate pair
  std::vector<bool>& reused = impl.reusedManifolds;
  reused.clear();
  const double margin = m_settings.speculativeMargin;
  std::size_t previous = 0;  // m_manifolds is sorted by (a, b) as rawPairs is: one merge walk
  for (const detail::Broadphase::Pair& pair : impl.rawPairs) {
    if (fresh.size() == kMaxManifolds) {
      m_budget.manifoldsLimited = true;
      break;
    }
    const ColliderId idA = pair.a;
    const ColliderId idB = pair.b;
    const Collider& ca = *pair.colliderA;
    const Collider& cb = *pair.colliderB;
    m_candidates.push_back({idA, idB, ca.owner, cb.owner});
    while (previous < m_manifolds.size() &&
           std::pair{m_manifolds[previous].a, m_manifolds[previous].b} < std::pair{idA, idB}) {
      ++previous;
    }
    if (previous < m_manifolds.size() && m_manifolds[previous].a == idA &&
        m_manifolds[previous].b == idB) {
      Manifold& refreshed = fresh.emplace_back();
      if (detail::refreshFromCache(m_manifolds[previous], ca.cache, cb.cache, margin, refreshed)) {
        ++m_cacheStats.reused;
        reused.push_back(true);
        continue;
      }
      fresh.pop_back();
    }
    if (detail::separationLowerBound(ca.shape, ca.worldPose, cb.shape, cb.worldPose) >
        margin + detail::kSeparationSlack) {
      ++m_cacheStats.separated;
      continue;
    }
    ++m_cacheStats.narrowphase;
    std::optional<Manifold> m = detail::collideChecked(ca.shape, *ca.fcl, ca.worldPose, cb.shape,
                                                       *cb.fcl, cb.worldPose, margin);
    if (!m) {
      continue;
    }
    m->a = idA;
    m->b = idB;
    m->ownerA = ca.owner;
    m->ownerB = cb.owner;
    for (ContactPoint& p : m->contacts()) {
      // The narrowphase anchors are in the shapes' frames; the solver wants the bodies'.
      p.localA = ca.localPose.transformPoint(p.localA);
      p.localB = cb.localPose.transformPoint(p.localB);
    }
    detail::recordBuild(*m, ca.worldPose, cb.worldPose, margin);
    fresh.push_back(*m);
    reused.push_back(false);
  }

  // Persistence: both lists are sorted by (a, b), so one merge walk pairs them.
  m_begin.clear();
  m_persist.clear();
  m_end.clear();
  auto key = [](const Manifold& m) { return std::pair{m.a, m.b}; };
  auto event = [](const Manifold& m) { return ContactPair{m.a, m.b, m.ownerA, m.ownerB}; };
  std::size_t old = 0;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    Manifold& m = fresh[i];
    while (old < m_manifolds.size() && key(m_manifolds[old]) < key(m)) {
      m_end.push_back(event(m_manifolds[old++]));
    }
    if (old < m_manifolds.size() && key(m_manifolds[old]) == key(m)) {
      // A reused manifold's points are the old ones: refreshFromCache carried them over.
      if (!reused[i]) {
        detail::matchManifold(m_manifolds[old], m, m_settings);
      }
      ++old;
      m_persist.push_back(event(m));
    } else {
      m_begin.push_back(event(m));
    }
  }
  while (old < m_manifolds.size()) {
    m_end.push_back(event(m_manifolds[old++]));
  }
  std::swap(m_manifolds, fresh);
}

std::optional<RayHit> CollisionWorld::rayCast(const Vec3& origin, const Vec3& direction,
                                              double maxDistance, std::uint32_t mask) const {
  detail::requireFinite(origin, "origin");
  detail::requireFinite(direction, "direction");
  detail::requirePositive(direction.norm(), "|direction|");
  detail::requireNonNegative(maxDistance, "max_distance");
  const Vec3 unit = direction.normalized();
  std::optional<RayHit> nearest;
  for (const auto& [id, c] : m_impl->colliders) {
    if ((c.group & mask) == 0 || !rayHitsAabb(c.aabb, origin, unit, maxDistance)) {
      continue;
    }
    const std::optional<ShapeRayHit> hit = collision::rayCast(c.shape, c.worldPose, origin, unit,
                                                              maxDistance);
    // Strictly nearer only: on a tie the lower id, met first, stays.
    if (hit && (!nearest || hit->distance < nearest->distance)) {
      nearest = RayHit{id, c.owner, hit->point, hit->normal, hit->distance, hit->startedInside};
    }
  }
  return nearest;
}

}  // namespace tumble::collision
