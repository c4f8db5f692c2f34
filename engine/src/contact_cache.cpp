#include "tumble/contact_cache.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "tumble/error.h"
#include "tumble/internal/capacity.h"
#include "tumble/internal/validation.h"

namespace tumble {
namespace {

using collision::ContactPair;
using collision::Manifold;

// The friction impulse and the drift are vectors in the contact plane, kept as components along
// the tangents: when the normal turns, the vector is carried over and read along the new ones.
std::array<double, 2> reprojected(const std::array<double, 2>& along, const ManifoldMemory& from,
                                  const ManifoldMemory& to) {
  const Vec3 vector = along[0] * from.tangent1 + along[1] * from.tangent2;
  return {vector.dot(to.tangent1), vector.dot(to.tangent2)};
}

void carryPoint(const ManifoldMemory& previous, const PointMemory& from, ManifoldMemory& fresh,
                PointMemory& to) {
  to.id = from.id;
  to.age = from.age + 1;
  to.normalImpulse = from.normalImpulse;
  to.tangentImpulse = reprojected(from.tangentImpulse, previous, fresh);
  to.drift = reprojected(from.drift, previous, fresh);
}

// Persistence without feature ids: FCL names no features, so a point the narrowphase found is
// recognised by where it sits on both bodies (local anchors) while the normal has not turned
// much. Unmatched points get ids no point of `previous` used, and no impulses.
void matchPoints(const ManifoldMemory& previous, ManifoldMemory& fresh) {
  std::uint32_t nextId = 0;
  for (const PointMemory& p : previous.contacts()) nextId = std::max(nextId, p.id + 1);
  struct Candidate {
    double distanceSq;
    std::size_t fresh;
    std::size_t old;
  };
  std::array<Candidate, collision::kMaxManifoldPoints * collision::kMaxManifoldPoints> candidates{};
  std::size_t count = 0;
  if (previous.normal.dot(fresh.normal) >= std::cos(kContactMatchAngle)) {
    const double limitSq = kContactMatchDistance * kContactMatchDistance;
    for (std::size_t i = 0; i < fresh.pointCount; ++i) {
      for (std::size_t j = 0; j < previous.pointCount; ++j) {
        const double dA = (fresh.points[i].localA - previous.points[j].localA).squaredNorm();
        const double dB = (fresh.points[i].localB - previous.points[j].localB).squaredNorm();
        if (dA <= limitSq && dB <= limitSq) candidates[count++] = {dA + dB, i, j};
      }
    }
  }
  // Closest pairs first, ties by index, so the assignment does not depend on point order luck.
  std::sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(count),
            [](const Candidate& x, const Candidate& y) {
              if (x.distanceSq != y.distanceSq) return x.distanceSq < y.distanceSq;
              return x.fresh != y.fresh ? x.fresh < y.fresh : x.old < y.old;
            });
  std::array<bool, collision::kMaxManifoldPoints> freshTaken{};
  std::array<bool, collision::kMaxManifoldPoints> oldTaken{};
  for (std::size_t k = 0; k < count; ++k) {
    const Candidate& c = candidates[k];
    if (freshTaken[c.fresh] || oldTaken[c.old]) continue;
    freshTaken[c.fresh] = true;
    oldTaken[c.old] = true;
    carryPoint(previous, previous.points[c.old], fresh, fresh.points[c.fresh]);
  }
  for (std::size_t i = 0; i < fresh.pointCount; ++i) {
    if (!freshTaken[i]) fresh.points[i].id = nextId++;
  }
}

// What the memory keeps of the manifold itself: its pair, frame and anchors.
void takeGeometry(const Manifold& m, ManifoldMemory& out) {
  out.a = m.a;
  out.b = m.b;
  out.ownerA = m.ownerA;
  out.ownerB = m.ownerB;
  out.normal = m.normal;
  out.tangent1 = m.tangent1;
  out.tangent2 = m.tangent2;
  out.pointCount = m.pointCount;
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    out.points[i].localA = m.points[i].localA;
    out.points[i].localB = m.points[i].localB;
  }
}

// The memory of a manifold, with no impulses yet: ids in point order, as for a new pair.
void startMemory(const Manifold& m, ManifoldMemory& out) {
  takeGeometry(m, out);
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    PointMemory& p = out.points[i];
    p.id = static_cast<std::uint32_t>(i);
    p.age = 0;
    p.normalImpulse = 0.0;
    p.tangentImpulse = {0.0, 0.0};
    p.drift = {0.0, 0.0};
  }
}

// A manifold of a pair that was in contact: the pair cache's points are their old selves, and
// only the narrowphase's need matching.
void continueMemory(const ManifoldMemory& previous, const Manifold& m, ManifoldMemory& out) {
  // The collision world refreshes a manifold whole, each old point at most once; one whose points
  // do not each name a point of the previous memory of their own (a manifold made by hand) is
  // matched instead.
  bool refreshed = m.pointCount > 0;
  unsigned named = 0;  // a bit per previous point
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    const unsigned from = m.points[i].refreshedFrom;
    refreshed = refreshed && from < previous.pointCount && (named & (1u << from)) == 0;
    if (refreshed) named |= 1u << from;
  }
  if (!refreshed) {
    startMemory(m, out);
    matchPoints(previous, out);
    return;
  }
  takeGeometry(m, out);
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    carryPoint(previous, previous.points[m.points[i].refreshedFrom], out, out.points[i]);
  }
}

ContactPair eventOf(const ManifoldMemory& m) { return {m.a, m.b, m.ownerA, m.ownerB}; }

}  // namespace

void ContactCache::update(std::span<const Manifold> manifolds) {
  std::vector<ManifoldMemory>& fresh = spareMemories_;
  detail::reserveGrowing(fresh, manifolds.size());
  fresh.resize(manifolds.size());
  spareBegin_.clear();
  sparePersist_.clear();
  spareEnd_.clear();
  // Both lists are sorted by (a, b), so one merge walk pairs them.
  const auto key = [](const auto& m) { return std::pair{m.a, m.b}; };
  std::size_t old = 0;
  for (std::size_t i = 0; i < manifolds.size(); ++i) {
    const Manifold& m = manifolds[i];
    while (old < memories_.size() && key(memories_[old]) < key(m)) {
      spareEnd_.push_back(eventOf(memories_[old++]));
    }
    if (old < memories_.size() && key(memories_[old]) == key(m)) {
      continueMemory(memories_[old++], m, fresh[i]);
      sparePersist_.push_back(eventOf(fresh[i]));
    } else {
      startMemory(m, fresh[i]);
      spareBegin_.push_back(eventOf(fresh[i]));
    }
  }
  while (old < memories_.size()) spareEnd_.push_back(eventOf(memories_[old++]));
  memories_.swap(fresh);
  begin_.swap(spareBegin_);
  persist_.swap(sparePersist_);
  end_.swap(spareEnd_);
  updatesSinceMark_ = std::min(updatesSinceMark_ + 1, kNothingToUndo);
}

bool ContactCache::undoToMark() {
  if (updatesSinceMark_ >= kNothingToUndo) return false;
  if (updatesSinceMark_ == 1) {
    // The state the update replaced is still whole in the spare rooms.
    memories_.swap(spareMemories_);
    begin_.swap(spareBegin_);
    persist_.swap(sparePersist_);
    end_.swap(spareEnd_);
  }
  updatesSinceMark_ = 0;
  return true;
}

void ContactCache::save(ContactCacheState& out) const {
  detail::reserveGrowing(out.memories, memories_.size());
  out.memories.assign(memories_.begin(), memories_.end());
  out.beginEvents.assign(begin_.begin(), begin_.end());
  out.persistEvents.assign(persist_.begin(), persist_.end());
  out.endEvents.assign(end_.begin(), end_.end());
}

void ContactCache::restore(const ContactCacheState& state) {
  memories_.assign(state.memories.begin(), state.memories.end());
  begin_.assign(state.beginEvents.begin(), state.beginEvents.end());
  persist_.assign(state.persistEvents.begin(), state.persistEvents.end());
  end_.assign(state.endEvents.begin(), state.endEvents.end());
  updatesSinceMark_ = kNothingToUndo;  // what it replaced is not kept
}

void validate(const ContactCacheState& state, std::span<const Manifold> manifolds) {
  if (state.memories.size() != manifolds.size()) {
    detail::throwField("contacts.memories", state.memories.size(),
                       "must hold one memory per manifold (" + std::to_string(manifolds.size()) +
                           ")");
  }
  for (std::size_t i = 0; i < manifolds.size(); ++i) {
    const ManifoldMemory& memory = state.memories[i];
    const Manifold& m = manifolds[i];
    const std::string field = collision::detail::indexedField("contacts.manifolds", i);
    if (memory.a != m.a || memory.b != m.b || memory.ownerA != m.ownerA ||
        memory.ownerB != m.ownerB || memory.pointCount != m.pointCount ||
        memory.normal != m.normal || memory.tangent1 != m.tangent1 ||
        memory.tangent2 != m.tangent2) {
      detail::throwField(field, std::to_string(m.a) + ", " + std::to_string(m.b),
                         "its memory names another pair, owners, frame or point count");
    }
    for (std::size_t k = 0; k < memory.pointCount; ++k) {
      const PointMemory& p = memory.points[k];
      const std::string at = collision::detail::indexedField(field + ".points", k);
      if (p.localA != m.points[k].localA || p.localB != m.points[k].localB) {
        detail::throwField(at + ".local_a, .local_b", k, "differ from the manifold's anchors");
      }
      collision::detail::requireNonNegative(p.normalImpulse, at + ".normal_impulse");
      collision::detail::requireFinite(p.tangentImpulse[0], at + ".tangent_impulse[0]");
      collision::detail::requireFinite(p.tangentImpulse[1], at + ".tangent_impulse[1]");
      collision::detail::requireFinite(p.drift[0], at + ".drift[0]");
      collision::detail::requireFinite(p.drift[1], at + ".drift[1]");
      for (std::size_t j = 0; j < k; ++j) {
        if (memory.points[j].id == p.id) {
          detail::throwField(at + ".id", p.id, "is used twice in one manifold");
        }
      }
    }
  }
  collision::detail::requireSortedPairs(state.beginEvents, "contacts.begin_events");
  collision::detail::requireSortedPairs(state.persistEvents, "contacts.persist_events");
  collision::detail::requireSortedPairs(state.endEvents, "contacts.end_events");
}

}  // namespace tumble
