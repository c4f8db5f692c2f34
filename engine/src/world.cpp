#include "tumble/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <utility>

#include "contact_solver.h"
#include "field_checks.h"
#include "tumble/error.h"
#include "tumble/internal/validation.h"
#include "tumble/world_settings_fields.h"

namespace tumble {

using collision::detail::requireFinite;
using collision::detail::requirePosition;
using collision::detail::requireUnitQuaternion;

void validate(const WorldSettings& settings) {
  detail::checkFields(kWorldSettingsFields, settings);
}

World::World(const WorldSettings& settings)
    : settings_(settings), solver_(std::make_unique<detail::ImpulseSolver>()) {
  validate(settings_);
  collision_.setThreads(settings_.threads);
}

World::~World() = default;

void World::setSettings(const WorldSettings& settings) {
  validate(settings);
  // Sleeping bodies were judged at rest under the old gravity and with sleeping on.
  const bool wakeAll = !settings.sleeping || settings.gravity != settings_.gravity;
  collision_.setThreads(settings.threads);
  settings_ = settings;
  if (wakeAll) {
    for (Slot& slot : slots_) wakeBody(slot.body);
  }
}

namespace {

std::uint64_t ownerOf(BodyId id) { return (std::uint64_t{id.index} << 32) | id.generation; }

}  // namespace

BodyId World::bodyOf(std::uint64_t owner) {
  return {static_cast<std::uint32_t>(owner >> 32), static_cast<std::uint32_t>(owner & 0xFFFFFFFFu)};
}

BodyId World::createBody(const BodyDef& def) {
  Body body = Body::fromDef(def);  // throws before the world is touched
  const bool reuse = !freeSlots_.empty();
  if (!reuse && slots_.size() >= BodyId{}.index) {
    throw Error("createBody: every body index is in use (the default id's index is never issued)");
  }
  const std::uint32_t index = reuse ? freeSlots_.back() : static_cast<std::uint32_t>(slots_.size());
  const std::uint32_t generation = (reuse ? slots_[index].generation : 0) + 1;
  const BodyId id{index, generation};

  collision::ColliderDef collider;
  collider.shape = body.shape_;
  collider.localPose = body.colliderPose_;
  collider.bodyPose = body.pose();
  collider.owner = ownerOf(id);
  collider.isStatic = body.type_ == BodyType::Static;
  collider.group = body.collisionGroup_;
  collider.mask = body.collisionMask_;
  body.collider_ = collision_.add(collider);  // the last call that may throw

  if (reuse) {
    freeSlots_.pop_back();
  } else {
    slots_.emplace_back();
  }
  Slot& slot = slots_[index];
  slot.generation = generation;
  slot.alive = true;
  slot.body = std::move(body);
  ++liveBodies_;
  return id;
}

void World::destroyBody(BodyId id) {
  wakeTouching(mutableBody(id));
  collision_.remove(mutableBody(id).collider_);
  Slot& slot = slots_[id.index];
  slot.alive = false;
  slot.body = Body{};
  // A slot that has issued the largest generation is retired: reused, it would wrap to 0, which
  // is never issued, and then repeat ids that were.
  if (slot.generation != std::numeric_limits<std::uint32_t>::max()) freeSlots_.push_back(id.index);
  --liveBodies_;
}

bool World::isValid(BodyId id) const {
  return id.index < slots_.size() && slots_[id.index].alive &&
         slots_[id.index].generation == id.generation;
}

const Body& World::body(BodyId id) const {
  if (!isValid(id)) {
    std::ostringstream value;
    value << "{index " << id.index << ", generation " << id.generation << "}";
    detail::throwField("body id", value.str(),
                       "no such body in this world (never created, or destroyed)");
  }
  return slots_[id.index].body;
}

Body& World::mutableBody(BodyId id) { return const_cast<Body&>(std::as_const(*this).body(id)); }

std::vector<BodyId> World::bodyIds() const {
  std::vector<BodyId> ids;
  ids.reserve(liveBodies_);
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].alive) ids.push_back({i, slots_[i].generation});
  }
  return ids;
}

namespace {

// Adds `increment` to `accumulator` unless the sum would overflow; the message names `field`.
void accumulate(Vec3& accumulator, const Vec3& increment, const char* field) {
  const Vec3 sum = accumulator + increment;
  if (!sum.allFinite()) {
    detail::throwField(field, increment.transpose(),
                       "adding it would overflow the body's accumulated value");
  }
  accumulator = sum;
}

// Adds a linear and an angular increment together: if either sum would overflow, neither changes,
// so a refused call leaves the body as it was.
void accumulatePair(Vec3& linear, Vec3& angular, const Vec3& linearIncrement,
                    const Vec3& angularIncrement, const char* field) {
  Vec3 newLinear = linear, newAngular = angular;
  accumulate(newLinear, linearIncrement, field);
  accumulate(newAngular, angularIncrement, field);
  linear = newLinear;
  angular = newAngular;
}

}  // namespace

void World::addForce(BodyId id, const Vec3& force) {
  requireFinite(force, "force");
  Body& b = mutableBody(id);
  if (!b.isDynamic()) return;
  accumulate(b.force_, force, "force");
  if (!force.isZero(0.0)) wakeBody(b);
}

void World::addForceAtPosition(BodyId id, const Vec3& force, const Vec3& worldPoint) {
  requireFinite(force, "force");
  requireFinite(worldPoint, "position");
  Body& b = mutableBody(id);
  if (!b.isDynamic()) return;
  accumulatePair(b.force_, b.torque_, force, (worldPoint - b.position_).cross(force), "force");
  if (!force.isZero(0.0)) wakeBody(b);
}

void World::addTorque(BodyId id, const Vec3& torque) {
  requireFinite(torque, "torque");
  Body& b = mutableBody(id);
  if (!b.isDynamic()) return;
  accumulate(b.torque_, torque, "torque");
  if (!torque.isZero(0.0)) wakeBody(b);
}

void World::clearForces(BodyId id) {
  Body& b = mutableBody(id);
  b.force_.setZero();
  b.torque_.setZero();
}

void World::clearForces() {
  for (Slot& slot : slots_) {
    slot.body.force_.setZero();
    slot.body.torque_.setZero();
  }
}

void World::applyLinearImpulse(BodyId id, const Vec3& impulse) {
  applyImpulseAtPosition(id, impulse, body(id).position());
}

void World::applyImpulseAtPosition(BodyId id, const Vec3& impulse, const Vec3& worldPoint) {
  requireFinite(impulse, "impulse");
  requireFinite(worldPoint, "position");
  Body& b = mutableBody(id);
  if (!b.isDynamic()) return;
  accumulatePair(b.linearVelocity_, b.angularVelocity_, b.inverseMass_ * impulse,
                 b.inverseInertiaWorld_ * (worldPoint - b.position_).cross(impulse), "impulse");
  if (!impulse.isZero(0.0)) wakeBody(b);
}

void World::applyAngularImpulse(BodyId id, const Vec3& impulse) {
  requireFinite(impulse, "angular_impulse");
  Body& b = mutableBody(id);
  if (!b.isDynamic()) return;
  accumulate(b.angularVelocity_, b.inverseInertiaWorld_ * impulse, "angular_impulse");
  if (!impulse.isZero(0.0)) wakeBody(b);
}

void World::setPose(BodyId id, const Pose& pose) {
  requirePosition(pose.position, "position");
  requireUnitQuaternion(pose.orientation, "orientation");
  Body& b = mutableBody(id);
  b.position_ = pose.position;
  b.orientation_ = pose.orientation.normalized();
  b.refreshWorldInertia();
  collision_.setBodyPose(b.collider_, b.pose());
  wakeBody(b);
}

void World::setLinearVelocity(BodyId id, const Vec3& velocity) {
  requireFinite(velocity, "linear_velocity");
  Body& b = mutableBody(id);
  if (b.type_ == BodyType::Static) return;
  b.linearVelocity_ = velocity;
  wakeBody(b);
}

void World::setAngularVelocity(BodyId id, const Vec3& velocity) {
  requireFinite(velocity, "angular_velocity");
  Body& b = mutableBody(id);
  if (b.type_ == BodyType::Static) return;
  b.angularVelocity_ = velocity;
  wakeBody(b);
}

void World::syncColliderPoses() {
  for (const Slot& slot : slots_) {
    if (slot.alive && slot.body.type_ != BodyType::Static) {
      collision_.setBodyPose(slot.body.collider_, slot.body.pose());
    }
  }
}

void World::updateContacts() {
  collision_.update();
  contactCache_.update(collision_.manifolds());
}

std::vector<World::ContactEvent> World::contactEvents(ContactEventKind kind) const {
  const std::vector<collision::ContactPair>& pairs =
      kind == ContactEventKind::Begin     ? contactCache_.beginEvents()
      : kind == ContactEventKind::Persist ? contactCache_.persistEvents()
                                          : contactCache_.endEvents();
  std::vector<ContactEvent> events;
  events.reserve(pairs.size());
  const std::span<const collision::Manifold> manifolds = collision_.manifolds();
  for (const collision::ContactPair& pair : pairs) {
    ContactEvent event{bodyOf(pair.ownerA), bodyOf(pair.ownerB)};
    // Manifolds are sorted by collider pair, so the live one for this pair is found by bisection.
    const auto it =
        std::lower_bound(manifolds.begin(), manifolds.end(), pair,
                         [](const collision::Manifold& m, const collision::ContactPair& p) {
                           return std::pair(m.a, m.b) < std::pair(p.a, p.b);
                         });
    if (kind != ContactEventKind::End && it != manifolds.end() && it->a == pair.a &&
        it->b == pair.b) {
      event.normal = it->normal;
      const ManifoldMemory& memory =
          contactCache_.memories()[static_cast<std::size_t>(it - manifolds.begin())];
      for (std::size_t i = 0; i < it->pointCount; ++i) {
        event.point += it->points[i].position / double(it->pointCount);
        if (lastSubstep_ > 0.0) event.normalForce += memory.points[i].normalImpulse / lastSubstep_;
      }
    }
    events.push_back(event);
  }
  return events;
}

std::optional<World::RayHit> World::rayCast(const Vec3& origin, const Vec3& direction,
                                            double maxDistance, std::uint32_t mask) const {
  const std::optional<collision::RayHit> hit =
      collision_.rayCast(origin, direction, maxDistance, mask);
  if (!hit) return std::nullopt;
  return RayHit{bodyOf(hit->owner), hit->point, hit->normal, hit->distance, hit->startedInside};
}

double World::kineticEnergy() const {
  double total = 0.0;
  for (const Slot& slot : slots_) {
    if (slot.alive && slot.body.isDynamic()) total += slot.body.kineticEnergy();
  }
  return total;
}

Vec3 World::linearMomentum() const {
  Vec3 total = Vec3::Zero();
  for (const Slot& slot : slots_) {
    if (slot.alive && slot.body.isDynamic()) total += slot.body.linearMomentum();
  }
  return total;
}

Vec3 World::angularMomentum() const {
  Vec3 total = Vec3::Zero();
  for (const Slot& slot : slots_) {
    if (slot.alive && slot.body.isDynamic()) total += slot.body.angularMomentum();
  }
  return total;
}

}  // namespace tumble
