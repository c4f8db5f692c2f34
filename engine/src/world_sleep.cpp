// Island sleeping. Islands are rebuilt every step from the contact manifolds (union-find over
// the dynamic bodies that share one), so waking and falling asleep always see the same groups:
// a sleeping body is never left inside an island that moves, which is what lets the solver skip
// it outright.

#include <algorithm>
#include <limits>
#include <numeric>

#include "tumble/world.h"

namespace tumble {
namespace {

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving keeps the trees flat
    i = parent[i];
  }
  return i;
}

void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  // The smaller slot becomes the root, so the grouping does not depend on manifold order.
  if (a < b) parent[b] = a;
  if (b < a) parent[a] = b;
}

bool isMoving(const Body& b) {
  return !b.linearVelocity().isZero(0.0) || !b.angularVelocity().isZero(0.0);
}

}  // namespace

void World::wakeBody(Body& b) {
  b.asleep_ = false;
  b.restingTime_ = 0.0;
}

void World::wakeTouchedIslands() {
  islandParent_.resize(slots_.size());
  std::iota(islandParent_.begin(), islandParent_.end(), 0u);
  if (!settings_.sleeping) return;
  std::vector<bool> shaken(slots_.size(), false);  // touched by a moving kinematic body
  for (const collision::Manifold& m : collision_.manifolds()) {
    if (m.pointCount == 0) continue;
    const auto slotA = static_cast<std::uint32_t>(m.ownerA >> 32);
    const auto slotB = static_cast<std::uint32_t>(m.ownerB >> 32);
    const Body& a = slots_[slotA].body;
    const Body& b = slots_[slotB].body;
    if (a.isDynamic() && b.isDynamic()) {
      unite(islandParent_, slotA, slotB);
    } else if (a.isDynamic() && b.type_ == BodyType::Kinematic && isMoving(b)) {
      shaken[slotA] = true;
    } else if (b.isDynamic() && a.type_ == BodyType::Kinematic && isMoving(a)) {
      shaken[slotB] = true;
    }
  }
  std::vector<bool> islandAwake(slots_.size(), false);
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    const Body& b = slots_[i].body;
    if (slots_[i].alive && b.isDynamic() && (!b.asleep_ || shaken[i])) {
      islandAwake[findRoot(islandParent_, i)] = true;
    }
  }
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    Body& b = slots_[i].body;
    if (slots_[i].alive && b.asleep_ && islandAwake[findRoot(islandParent_, i)]) wakeBody(b);
  }
}

void World::sendRestingIslandsToSleep(double dt) {
  if (!settings_.sleeping) return;
  const double linear2 = settings_.sleepLinearSpeed * settings_.sleepLinearSpeed;
  const double angular2 = settings_.sleepAngularSpeed * settings_.sleepAngularSpeed;
  std::vector<double> islandRest(slots_.size(), std::numeric_limits<double>::infinity());
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    Body& b = slots_[i].body;
    if (!slots_[i].alive || !b.isDynamic() || b.asleep_) continue;
    const bool resting =
        b.linearVelocity_.squaredNorm() < linear2 && b.angularVelocity_.squaredNorm() < angular2;
    b.restingTime_ = resting ? b.restingTime_ + dt : 0.0;
    double& rest = islandRest[findRoot(islandParent_, i)];
    rest = std::min(rest, b.restingTime_);
  }
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    Body& b = slots_[i].body;
    if (!slots_[i].alive || !b.isDynamic() || b.asleep_) continue;
    if (islandRest[findRoot(islandParent_, i)] >= settings_.sleepTime) {
      b.asleep_ = true;
      b.linearVelocity_.setZero();
      b.angularVelocity_.setZero();
    }
  }
}

void World::wakeTouching(const Body& removed) {
  for (const collision::Manifold& m : collision_.manifolds()) {
    const bool onA = m.a == removed.collider_, onB = m.b == removed.collider_;
    if (!onA && !onB) continue;
    Body& other = slots_[static_cast<std::size_t>((onA ? m.ownerB : m.ownerA) >> 32)].body;
    wakeBody(other);
  }
}

}  // namespace tumble
