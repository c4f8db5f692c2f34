// CollisionWorld's state as values: the undo of one update() and the whole world's export and
// import. Import validates everything before it touches the world, so a bad state changes nothing.

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "collision_world_impl.h"
#include "tumble/internal/capacity.h"

namespace tumble::collision {
namespace {

using OwnerOf = std::function<const std::uint64_t*(ColliderId)>;

void requireUnitVector(const Vec3& v, const std::string& field) {
  detail::requireFinite(v, field);
  if (!(std::abs(v.norm() - 1.0) <= 1e-6)) {
    tumble::detail::throwField(field, v.norm(), "must have unit length (this is its length)");
  }
}

// Ids below nextId have been handed out; a manifold may still name a removed collider until the
// next update ends it, so only a collider that still exists must agree on its owner.
void checkPairIds(ColliderId a, ColliderId b, ColliderId nextId, const std::string& field) {
  if (a == 0 || !(a < b) || b >= nextId) {
    tumble::detail::throwField(field + ".a, .b", std::to_string(a) + ", " + std::to_string(b),
                               "must satisfy 0 < a < b < next_id = " + std::to_string(nextId));
  }
}

void checkOwner(ColliderId id, std::uint64_t owner, const OwnerOf& ownerOf,
                const std::string& field) {
  const std::uint64_t* actual = ownerOf(id);
  if (actual != nullptr && *actual != owner) {
    tumble::detail::throwField(field, owner,
                               "differs from the owner of collider " + std::to_string(id));
  }
}

// The pose as stored, not renormalised: a restored world must see the very same bits.
void checkStoredPose(const Pose& pose, const std::string& field) {
  detail::checkedPose(pose, field);
}

void checkManifold(const Manifold& m, ColliderId nextId, const OwnerOf& ownerOf,
                   const std::string& field) {
  checkPairIds(m.a, m.b, nextId, field);
  checkOwner(m.a, m.ownerA, ownerOf, field + ".owner_a");
  checkOwner(m.b, m.ownerB, ownerOf, field + ".owner_b");
  requireUnitVector(m.normal, field + ".normal");
  requireUnitVector(m.tangent1, field + ".tangent1");
  requireUnitVector(m.tangent2, field + ".tangent2");
  // Checked whether in use or not, so that a stored state has no unchecked numbers in it.
  checkStoredPose(m.build.relativePose, field + ".build.relative_pose");
  requireUnitVector(m.build.normalInA, field + ".build.normal_in_a");
  detail::requireNonNegative(m.build.margin, field + ".build.margin");
  if (m.pointCount > kMaxManifoldPoints) {
    tumble::detail::throwField(field + ".point_count", m.pointCount, "must be at most 4");
  }
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    const ContactPoint& p = m.points[i];
    const std::string at = detail::indexedField(field + ".points", i);
    detail::requireFinite(p.position, at + ".position");
    detail::requireFinite(p.localA, at + ".local_a");
    detail::requireFinite(p.localB, at + ".local_b");
    detail::requireFinite(p.depth, at + ".depth");
  }
}

void checkContactState(const ContactState& state, ColliderId nextId, const OwnerOf& ownerOf) {
  detail::checkSettings(state.settings);
  for (std::size_t i = 0; i < state.manifolds.size(); ++i) {
    const std::string field = detail::indexedField("contacts.manifolds", i);
    checkManifold(state.manifolds[i], nextId, ownerOf, field);
    if (i > 0) {
      const Manifold& before = state.manifolds[i - 1];
      const Manifold& m = state.manifolds[i];
      if (!(std::pair(before.a, before.b) < std::pair(m.a, m.b))) {
        tumble::detail::throwField(field + ".a, .b",
                                   std::to_string(m.a) + ", " + std::to_string(m.b),
                                   "manifolds must be sorted by (a, b), each pair once");
      }
    }
  }
  detail::requireSortedPairs(state.candidates, "contacts.candidates");
}

}  // namespace

void CollisionWorld::saveContactState(ContactState& out) const {
  out.settings = settings_;
  ::tumble::detail::reserveGrowing(out.manifolds, manifolds_.size());
  out.manifolds.assign(manifolds_.begin(), manifolds_.end());
  out.candidates.assign(candidates_.begin(), candidates_.end());
}

void CollisionWorld::restoreContactState(const ContactState& state) {
  const Impl& impl = *impl_;
  checkContactState(state, impl.nextId, [&impl](ColliderId id) -> const std::uint64_t* {
    auto it = impl.colliders.find(id);
    return it == impl.colliders.end() ? nullptr : &it->second.owner;
  });
  setSettings(state.settings);  // moves the broadphase boxes back if the margin changed
  impl_->updatesSinceMark = Impl::kNothingToUndo;  // what it replaced is not kept
  manifolds_.assign(state.manifolds.begin(), state.manifolds.end());
  candidates_.assign(state.candidates.begin(), state.candidates.end());
}

CollisionState CollisionWorld::exportState() const {
  CollisionState state;
  state.nextId = impl_->nextId;
  state.colliders.reserve(impl_->colliders.size());
  for (const auto& [id, c] : impl_->colliders) {
    state.colliders.push_back(
        {id, c.shape, c.localPose, c.worldPose, c.owner, c.isStatic, c.group, c.mask});
  }
  saveContactState(state.contacts);
  return state;
}

void validate(const CollisionState& state) {
  if (state.nextId == 0) {
    tumble::detail::throwField("next_id", state.nextId, "must be at least 1");
  }
  for (std::size_t i = 0; i < state.colliders.size(); ++i) {
    const ColliderRecord& c = state.colliders[i];
    const std::string field = detail::indexedField("colliders", i);
    if (c.id == 0 || c.id >= state.nextId || (i > 0 && !(state.colliders[i - 1].id < c.id))) {
      tumble::detail::throwField(field + ".id", c.id,
                                 "ids must ascend, each once, from 1 to below next_id = " +
                                     std::to_string(state.nextId));
    }
    validate(c.shape, (field + ".shape").c_str());
    checkStoredPose(c.localPose, field + ".local_pose");
    checkStoredPose(c.worldPose, field + ".world_pose");
  }
  checkContactState(state.contacts, state.nextId, [&state](ColliderId id) -> const std::uint64_t* {
    auto it = std::lower_bound(state.colliders.begin(), state.colliders.end(), id,
                               [](const ColliderRecord& c, ColliderId key) { return c.id < key; });
    return it != state.colliders.end() && it->id == id ? &it->owner : nullptr;
  });
}

void CollisionWorld::importState(const CollisionState& state) {
  validate(state);

  // Built aside and swapped in, so that nothing below can leave the world half imported.
  auto fresh = std::make_unique<Impl>();
  fresh->nextId = state.nextId;
  const double margin = state.contacts.settings.speculativeMargin;
  for (const ColliderRecord& record : state.colliders) {
    Impl::Collider c;
    c.shape = record.shape;
    c.localPose = record.localPose;
    c.place(record.worldPose);
    c.owner = record.owner;
    c.isStatic = record.isStatic;
    c.group = record.group;
    c.mask = record.mask;
    Impl::setShapeFields(c, fresh->shapes);
    const auto it = fresh->colliders.emplace(record.id, std::move(c)).first;
    fresh->addProxy(record.id, it->second, margin);
  }
  std::vector<Manifold> manifolds(state.contacts.manifolds);
  std::vector<ContactPair> candidates(state.contacts.candidates);

  impl_.swap(fresh);
  settings_ = state.contacts.settings;
  manifolds_.swap(manifolds);
  candidates_.swap(candidates);
}

}  // namespace tumble::collision
