#include "snapshot_codec.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <variant>

#include "contact_solver.h"
#include "tumble/body_def_fields.h"
#include "tumble/enum_names.h"
#include "tumble/internal/validation.h"
#include "tumble/mass_properties.h"
#include "tumble/world_settings_fields.h"

namespace tumble::detail {
namespace {

using collision::ColliderRecord;
using collision::CollisionState;
using collision::ContactPair;
using collision::Manifold;

std::uint64_t ownerOf(std::uint32_t index, std::uint32_t generation) {
  return (std::uint64_t{index} << 32) | generation;
}

// As World::createBody and destroyBody use them: the default id's index is never issued, so a
// world has fewer slots than that, and a slot whose generation reached the largest value is
// retired instead of wrapping to the never-issued generation 0 (tumble/body_id.h).
constexpr std::size_t kMaxSlots = BodyId{}.index;
constexpr std::uint32_t kRetiredGeneration = std::numeric_limits<std::uint32_t>::max();

// ---- writing ---------------------------------------------------------------------------------

void writeShape(ByteWriter& out, const collision::Shape& shape) {
  out.u8(static_cast<std::uint8_t>(shape.index()));
  if (const auto* s = std::get_if<collision::Sphere>(&shape)) {
    out.f64(s->radius);
  } else if (const auto* b = std::get_if<collision::Box>(&shape)) {
    out.vec3(b->halfExtents);
  } else {
    const auto& c = std::get<collision::Cone>(shape);
    out.f64(c.radius);
    out.f64(c.height);
  }
}

void put(ByteWriter& out, double v) { out.f64(v); }
void put(ByteWriter& out, int v) { out.i32(v); }
void put(ByteWriter& out, bool v) { out.boolean(v); }
void put(ByteWriter& out, const Vec3& v) { out.vec3(v); }
template <NamedEnum Enum>
void put(ByteWriter& out, Enum v) {
  out.u8(static_cast<std::uint8_t>(v));
}
void put(ByteWriter& out, const std::optional<SplittingAxes>& axes) {
  out.boolean(axes.has_value());
  for (int axis : axes.value_or(SplittingAxes{0, 1, 2})) out.i32(axis);
}

// Every stored setting, in table order.
void writeSettings(ByteWriter& out, const WorldSettings& s) {
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    if (field.stored != Stored::Never) put(out, field.of(s));
  });
}

void writePairs(ByteWriter& out, const std::vector<ContactPair>& pairs) {
  out.u32(static_cast<std::uint32_t>(pairs.size()));
  for (const ContactPair& p : pairs) {
    out.u32(p.a);
    out.u32(p.b);
    out.u64(p.ownerA);
    out.u64(p.ownerB);
  }
}

// A manifold and its memory, interleaved point by point: the anchors are stored once, as both
// hold the same.
void writeManifold(ByteWriter& out, const Manifold& m, const ManifoldMemory& memory) {
  out.u32(m.a);
  out.u32(m.b);
  out.u64(m.ownerA);
  out.u64(m.ownerB);
  out.vec3(m.normal);
  out.vec3(m.tangent1);
  out.vec3(m.tangent2);
  out.u8(static_cast<std::uint8_t>(m.pointCount));
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    const collision::ContactPoint& p = m.points[i];
    const PointMemory& kept = memory.points[i];
    out.vec3(p.position);
    out.vec3(p.localA);
    out.vec3(p.localB);
    out.f64(p.depth);
    out.u32(kept.id);
    out.u32(kept.age);
    out.f64(kept.normalImpulse);
    out.f64(kept.tangentImpulse[0]);
    out.f64(kept.tangentImpulse[1]);
    out.f64(kept.drift[0]);
    out.f64(kept.drift[1]);
  }
  // The pose the points were built at: a restored world reuses them exactly when this one would.
  out.boolean(m.build.valid);
  out.pose(m.build.relativePose);
  out.vec3(m.build.normalInA);
  out.f64(m.build.margin);
}

void writeCollision(ByteWriter& out, const CollisionState& state, const ContactCache& cache) {
  out.u32(state.nextId);
  out.u32(static_cast<std::uint32_t>(state.colliders.size()));
  for (const ColliderRecord& c : state.colliders) {
    out.u32(c.id);
    writeShape(out, c.shape);
    out.pose(c.localPose);
    out.pose(c.worldPose);
    out.u64(c.owner);
    out.boolean(c.isStatic);
    out.u32(c.group);
    out.u32(c.mask);
  }
  const collision::ContactState& contacts = state.contacts;
  out.f64(contacts.settings.speculativeMargin);
  out.f64(kContactMatchDistance);
  out.f64(kContactMatchAngle);
  out.u32(static_cast<std::uint32_t>(contacts.manifolds.size()));
  for (std::size_t i = 0; i < contacts.manifolds.size(); ++i)
    writeManifold(out, contacts.manifolds[i], cache.memories()[i]);
  writePairs(out, contacts.candidates);
  writePairs(out, cache.beginEvents());
  writePairs(out, cache.persistEvents());
  writePairs(out, cache.endEvents());
}

// ---- reading ---------------------------------------------------------------------------------

// Smallest encodings, for refusing counts that cannot fit before allocating for them.
constexpr std::size_t kMinSlotBytes = 5;
constexpr std::size_t kMinColliderBytes = 4 + 9 + 56 + 56 + 8 + 1 + 8;
constexpr std::size_t kMinManifoldBytes = 4 + 4 + 8 + 8 + 72 + 1 + (1 + 56 + 24 + 8);
constexpr std::size_t kPairBytes = 24;

template <typename Enum>
Enum readEnum(ByteReader& in, int last, std::string_view field) {
  const int v = in.u8();
  if (v > last) {
    in.fail(std::string(field) + " = " + std::to_string(v) + ": must be 0 to " +
            std::to_string(last));
  }
  return static_cast<Enum>(v);
}

collision::Shape readShape(ByteReader& in) {
  const int kind = in.u8();
  switch (kind) {
    case 0: return collision::Sphere{in.f64()};
    case 1: return collision::Box{in.vec3()};
    case 2: {
      const double radius = in.f64();
      return collision::Cone{radius, in.f64()};
    }
    default:
      in.fail("shape kind = " + std::to_string(kind) + ": must be 0 (sphere), 1 (box) or 2 (cone)");
  }
}

template <typename Record>
double take(ByteReader& in, const Field<Record, double>&) {
  return in.f64();
}
template <typename Record>
int take(ByteReader& in, const Field<Record, int>&) {
  return in.i32();
}
template <typename Record>
bool take(ByteReader& in, const Field<Record, bool>&) {
  return in.boolean();
}
template <typename Record>
Vec3 take(ByteReader& in, const Field<Record, Vec3>&) {
  return in.vec3();
}
template <typename Record, NamedEnum Enum>
Enum take(ByteReader& in, const Field<Record, Enum>& field) {
  return readEnum<Enum>(in, static_cast<int>(kEnumCount<Enum>) - 1, field.key);
}
template <typename Record>
std::optional<SplittingAxes> take(ByteReader& in,
                                  const Field<Record, std::optional<SplittingAxes>>& field) {
  const bool hasAxes = in.boolean();
  SplittingAxes axes{};
  for (int& axis : axes) axis = in.i32();
  if (hasAxes) return axes;
  // What the writer puts in the unused slots: any other bytes there are not a saved world.
  if (axes != SplittingAxes{0, 1, 2})
    in.fail(std::string(field.key) + ": with none set, the stored axes must be 0, 1, 2");
  return std::nullopt;
}

// Every stored setting, in table order; the others keep their defaults.
WorldSettings readSettings(ByteReader& in) {
  in.section("settings");
  WorldSettings s;
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    if (field.stored != Stored::Never) field.of(s) = take(in, field);
  });
  return s;
}

// Checks that throw "field = value: reason" get the reader's source and the section in front.
template <typename Check>
void checked(const ByteReader& in, Check&& check) {
  try {
    check();
  } catch (const Error& e) {
    in.fail(e.what());
  }
}

std::vector<ContactPair> readPairs(ByteReader& in) {
  std::vector<ContactPair> pairs(in.count(kPairBytes));
  for (ContactPair& p : pairs) {
    p.a = in.u32();
    p.b = in.u32();
    p.ownerA = in.u64();
    p.ownerB = in.u64();
  }
  return pairs;
}

void readManifold(ByteReader& in, Manifold& m, ManifoldMemory& memory) {
  m.a = in.u32();
  m.b = in.u32();
  m.ownerA = in.u64();
  m.ownerB = in.u64();
  m.normal = in.vec3();
  m.tangent1 = in.vec3();
  m.tangent2 = in.vec3();
  m.pointCount = in.u8();
  if (m.pointCount > collision::kMaxManifoldPoints) {
    in.fail("point_count = " + std::to_string(m.pointCount) + ": must be at most 4");
  }
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    collision::ContactPoint& p = m.points[i];
    PointMemory& kept = memory.points[i];
    p.position = in.vec3();
    p.localA = kept.localA = in.vec3();
    p.localB = kept.localB = in.vec3();
    p.depth = in.f64();
    kept.id = in.u32();
    kept.age = in.u32();
    kept.normalImpulse = in.f64();
    kept.tangentImpulse[0] = in.f64();
    kept.tangentImpulse[1] = in.f64();
    kept.drift[0] = in.f64();
    kept.drift[1] = in.f64();
  }
  m.build.valid = in.boolean();
  m.build.relativePose = in.pose();
  m.build.normalInA = in.vec3();
  m.build.margin = in.f64();
  memory.a = m.a;
  memory.b = m.b;
  memory.ownerA = m.ownerA;
  memory.ownerB = m.ownerB;
  memory.normal = m.normal;
  memory.tangent1 = m.tangent1;
  memory.tangent2 = m.tangent2;
  memory.pointCount = m.pointCount;
}

// The collision world's part of the contacts and the contact cache's, as stored together.
struct StoredCollision {
  CollisionState collision;
  ContactCacheState cache;
  double matchDistance = 0.0;  // m, as stored: the world only ever uses kContactMatchDistance
  double matchAngle = 0.0;     // rad, likewise kContactMatchAngle
};

StoredCollision readCollision(ByteReader& in) {
  StoredCollision stored;
  CollisionState& state = stored.collision;
  in.section("collision");
  state.nextId = in.u32();
  state.colliders.resize(in.count(kMinColliderBytes));
  for (std::size_t i = 0; i < state.colliders.size(); ++i) {
    in.section("collider " + std::to_string(i));
    ColliderRecord& c = state.colliders[i];
    c.id = in.u32();
    c.shape = readShape(in);
    c.localPose = in.pose();
    c.worldPose = in.pose();
    c.owner = in.u64();
    c.isStatic = in.boolean();
    c.group = in.u32();
    c.mask = in.u32();
  }
  in.section("contacts");
  collision::ContactState& contacts = state.contacts;
  contacts.settings.speculativeMargin = in.f64();
  stored.matchDistance = in.f64();
  stored.matchAngle = in.f64();
  contacts.manifolds.resize(in.count(kMinManifoldBytes));
  stored.cache.memories.resize(contacts.manifolds.size());
  for (std::size_t i = 0; i < contacts.manifolds.size(); ++i) {
    in.section("manifold " + std::to_string(i));
    readManifold(in, contacts.manifolds[i], stored.cache.memories[i]);
  }
  in.section("contact pairs");
  contacts.candidates = readPairs(in);
  stored.cache.beginEvents = readPairs(in);
  stored.cache.persistEvents = readPairs(in);
  stored.cache.endEvents = readPairs(in);
  return stored;
}

void requireZero(const Vec3& v, const char* field, const char* reason) {
  if (!v.isZero(0.0))
    tumble::detail::throwField(field, v.transpose(), std::string(reason) + ": must be 0");
}

bool sameBits(const Vec3& x, const Vec3& y) {
  ByteWriter a, b;
  a.vec3(x);
  b.vec3(y);
  return a.bytes() == b.bytes();
}

// The mass a dynamic body's definition gives, for this stored mass and inertia. A body holds
// either the inertia massPropertiesOf derived from its shape and mass (given a mass or a
// density), which for tiny or huge shapes may round to moments validate() would refuse, or mass
// properties given as such. The first is given back as that mass, so that fromDef derives the
// same bits again; anything else as mass properties, which fromDef checks.
void setMass(BodyDef& def, double mass, const Vec3& inertia) {
  for (const MassDistribution distribution :
       {MassDistribution::Solid, MassDistribution::ThinShell}) {
    if (distribution == MassDistribution::ThinShell &&
        !std::holds_alternative<collision::Sphere>(def.shape)) {
      continue;
    }
    try {
      if (sameBits(massPropertiesOf(def.shape, distribution, mass).principalInertia, inertia)) {
        def.mass = mass;
        def.massDistribution = distribution;
        return;
      }
    } catch (const Error&) {
      break;  // a shape or mass no body can have: fromDef names what is wrong
    }
  }
  def.massProperties = MassProperties{mass, inertia};
}

bool sameShape(const collision::Shape& x, const collision::Shape& y) {
  ByteWriter a, b;
  writeShape(a, x);
  writeShape(b, y);
  return a.bytes() == b.bytes();
}

bool samePose(const Pose& x, const Pose& y) {
  ByteWriter a, b;
  a.pose(x);
  b.pose(y);
  return a.bytes() == b.bytes();
}

const ColliderRecord* findCollider(const CollisionState& state, collision::ColliderId id) {
  const auto it = std::lower_bound(state.colliders.begin(), state.colliders.end(), id,
                                   [](const ColliderRecord& c, collision::ColliderId key) {
                                     return c.id < key;
                                   });
  return it != state.colliders.end() && it->id == id ? &*it : nullptr;
}

// Manifolds, candidates and events name bodies by owner handle, and the world indexes its slots
// with them (destroyBody wakes a manifold's other body before the next step ends the manifold).
// A handle must name a body this world issued: a slot it has, a generation that slot reached.
// A collider that still exists belongs to a live body and must agree with it; one that is gone
// belonged to a body that is gone too.
struct SlotState {
  std::uint32_t generation;
  bool alive;
};

class ContactReferences {
public:
  ContactReferences(const CollisionState& state, const std::vector<SlotState>& slots)
      : state_(state), slots_(slots) {}

  void check(collision::ColliderId id, std::uint64_t owner, const std::string& field) const {
    const auto index = static_cast<std::uint32_t>(owner >> 32);
    const auto generation = static_cast<std::uint32_t>(owner & 0xFFFFFFFFu);
    if (index >= slots_.size() || generation == 0 || generation > slots_[index].generation) {
      tumble::detail::throwField(field, describe(owner),
                                 "names no body this world issued (" +
                                     std::to_string(slots_.size()) + " slots)");
    }
    const ColliderRecord* collider = findCollider(state_, id);
    const bool live = slots_[index].alive && slots_[index].generation == generation;
    if (collider != nullptr ? collider->owner != owner : live) {
      tumble::detail::throwField(
          field, describe(owner),
          collider != nullptr ? "differs from the owner of collider " + std::to_string(id)
                              : "a live body, but collider " + std::to_string(id) + " is gone");
    }
  }

  template <typename Pair>
  void checkPair(const Pair& p, const std::string& field) const {
    if (p.ownerA == p.ownerB) {
      tumble::detail::throwField(field + ".owner_b", describe(p.ownerB),
                                 "a body never touches itself");
    }
    check(p.a, p.ownerA, field + ".owner_a");
    check(p.b, p.ownerB, field + ".owner_b");
  }

private:
  static std::string describe(std::uint64_t owner) {
    return "{index " + std::to_string(owner >> 32) + ", generation " +
           std::to_string(owner & 0xFFFFFFFFu) + "}";
  }
  const CollisionState& state_;
  const std::vector<SlotState>& slots_;
};

using PairKey = std::pair<collision::ColliderId, collision::ColliderId>;

template <typename Pair>
PairKey keyOf(const Pair& p) {
  return {p.a, p.b};
}

bool sameOwners(const Manifold& m, const ContactPair& p) {
  return m.ownerA == p.ownerA && m.ownerB == p.ownerB;
}

// Every update() rebuilds the manifolds from its candidate pairs and reports each manifold as
// begun or persisting and each vanished one as ended; nothing else changes those lists.
void checkContactReferences(const CollisionState& state, const ContactCacheState& cache,
                            const std::vector<SlotState>& slots) {
  const ContactReferences refs(state, slots);
  const collision::ContactState& contacts = state.contacts;
  for (std::size_t i = 0; i < contacts.manifolds.size(); ++i) {
    refs.checkPair(contacts.manifolds[i], collision::detail::indexedField("contacts.manifolds", i));
  }
  const std::pair<const std::vector<ContactPair>*, const char*> lists[] = {
      {&contacts.candidates, "contacts.candidates"},
      {&cache.beginEvents, "contacts.begin_events"},
      {&cache.persistEvents, "contacts.persist_events"},
      {&cache.endEvents, "contacts.end_events"}};
  for (const auto& [list, name] : lists) {
    for (std::size_t i = 0; i < list->size(); ++i)
      refs.checkPair((*list)[i], collision::detail::indexedField(name, i));
  }

  auto find = [](const std::vector<ContactPair>& pairs, const Manifold& m) -> const ContactPair* {
    const auto it =
        std::lower_bound(pairs.begin(), pairs.end(), keyOf(m),
                         [](const ContactPair& p, const PairKey& key) { return keyOf(p) < key; });
    return it != pairs.end() && keyOf(*it) == keyOf(m) ? &*it : nullptr;
  };
  for (std::size_t i = 0; i < contacts.manifolds.size(); ++i) {
    const Manifold& m = contacts.manifolds[i];
    const std::string field = collision::detail::indexedField("contacts.manifolds", i);
    const ContactPair* candidate = find(contacts.candidates, m);
    if (candidate == nullptr || !sameOwners(m, *candidate)) {
      throw Error(field + ": no candidate pair (" + std::to_string(m.a) + ", " +
                  std::to_string(m.b) + ") with its owners");
    }
    const ContactPair* begun = find(cache.beginEvents, m);
    const ContactPair* persisting = find(cache.persistEvents, m);
    if ((begun == nullptr) == (persisting == nullptr) ||
        !sameOwners(m, begun ? *begun : *persisting)) {
      throw Error(field +
                  ": must be in exactly one of begin_events and persist_events, with its owners");
    }
    if (find(cache.endEvents, m) != nullptr) {
      throw Error(field + ": its pair is also in end_events");
    }
  }
  // Each begun or persisting pair has its manifold (and the lists hold each pair once).
  if (cache.beginEvents.size() + cache.persistEvents.size() != contacts.manifolds.size()) {
    throw Error("contacts: " + std::to_string(cache.beginEvents.size()) + " begin and " +
                std::to_string(cache.persistEvents.size()) + " persist events for " +
                std::to_string(contacts.manifolds.size()) + " manifolds");
  }
}

}  // namespace

Body SnapshotCodec::readBody(ByteReader& in) {
  using namespace collision::detail;
  BodyDef def;
  def.type = readEnum<BodyType>(in, 2, "type");
  def.name = in.str();
  def.shape = readShape(in);
  const std::uint32_t collider = in.u32();
  def.collisionGroup = in.u32();
  def.collisionMask = in.u32();
  def.position = in.vec3();
  def.orientation = in.quat();
  def.linearVelocity = in.vec3();
  def.angularVelocity = in.vec3();
  const double mass = in.f64();
  const Vec3 inertia = in.vec3();
  const Vec3 force = in.vec3();
  const Vec3 torque = in.vec3();
  forEachField(kBodyDefFields, [&](const auto& field) { field.of(def) = take(in, field); });
  const bool asleep = in.boolean();
  const double restingTime = in.f64();

  Body b;
  checked(in, [&] {
    // What a definition does not hold: the forces since the last step and the time at rest.
    requireFinite(force, "force");
    requireFinite(torque, "torque");
    requireNonNegative(restingTime, "resting_time");
    if (def.type == BodyType::Dynamic) {
      setMass(def, mass, inertia);
    } else {
      // +0 exactly: the body keeps no mass of its own, so a -0 here would not save back as read.
      if (std::bit_cast<std::uint64_t>(mass) != 0 || !sameBits(inertia, Vec3::Zero())) {
        tumble::detail::throwField("mass", mass,
                                   "a static or kinematic body has no mass or inertia: must be 0");
      }
      // Forces, resting time and sleep only ever reach dynamic bodies, and nothing moves a static
      // one.
      requireZero(force, "force", "a static or kinematic body accumulates no force");
      requireZero(torque, "torque", "a static or kinematic body accumulates no torque");
      if (restingTime != 0.0) {
        tumble::detail::throwField("resting_time", restingTime,
                                   "only a dynamic body rests: must be 0");
      }
      if (asleep) throw Error("asleep = 1: only a dynamic body sleeps");
      if (def.type == BodyType::Static) {
        requireZero(def.linearVelocity, "linear_velocity", "a static body never moves");
        requireZero(def.angularVelocity, "angular_velocity", "a static body never moves");
      }
    }
    b = Body::fromDef(def);  // checked and derived as createBody does
  });
  // The restored world must hold the very same bits: the orientation as stored, not renormalised
  // as fromDef does, and a static body's velocities as stored (zero, but perhaps -0).
  b.orientation_ = def.orientation;
  b.linearVelocity_ = def.linearVelocity;
  b.angularVelocity_ = def.angularVelocity;
  b.refreshWorldInertia();
  b.collider_ = collider;
  b.force_ = force;
  b.torque_ = torque;
  b.asleep_ = asleep;
  b.restingTime_ = restingTime;
  return b;
}

void SnapshotCodec::writeBody(ByteWriter& out, const Body& b) {
  out.u8(static_cast<std::uint8_t>(b.type_));
  out.str(b.name_);
  writeShape(out, b.shape_);
  out.u32(b.collider_);
  out.u32(b.collisionGroup_);
  out.u32(b.collisionMask_);
  out.vec3(b.position_);
  out.quat(b.orientation_);
  out.vec3(b.linearVelocity_);
  out.vec3(b.angularVelocity_);
  out.f64(b.mass_);
  out.vec3(b.principalInertia_);
  out.vec3(b.force_);
  out.vec3(b.torque_);
  BodyDef scalars;
  b.getScalars(scalars);
  forEachField(kBodyDefFields, [&](const auto& field) { put(out, field.of(scalars)); });
  out.boolean(b.asleep_);
  out.f64(b.restingTime_);
}

void SnapshotCodec::encode(const World& world, ByteWriter& out) {
  writeSettings(out, world.settings_);
  out.f64(world.time_);
  out.u64(world.steps_);
  out.f64(world.lastSubstep_);
  out.u64(world.solvedPoints_);
  out.u64(world.solverPasses_);
  out.u32(static_cast<std::uint32_t>(world.slots_.size()));
  for (const World::Slot& slot : world.slots_) {
    out.u32(slot.generation);
    out.boolean(slot.alive);
    if (slot.alive) writeBody(out, slot.body);
  }
  out.u32(static_cast<std::uint32_t>(world.freeSlots_.size()));
  for (std::uint32_t index : world.freeSlots_) out.u32(index);
  writeCollision(out, world.collision_.exportState(), world.contactCache_);
}

void SnapshotCodec::decodeInto(World& world, ByteReader& in) {
  WorldSettings settings = readSettings(in);
  // The thread count is how this process runs the world, not part of its state (any count
  // gives the same states), so the world keeps its own.
  settings.threads = world.settings_.threads;
  checked(in, [&] { validate(settings); });
  in.section("world");
  const double time = in.f64();
  const std::uint64_t steps = in.u64();
  const double lastSubstep = in.f64();
  const std::uint64_t solvedPoints = in.u64();
  const std::uint64_t solverPasses = in.u64();
  checked(in, [&] {
    collision::detail::requireNonNegative(time, "time");
    collision::detail::requireInRange(lastSubstep, 0.0, kMaxTimeStep, "last_substep");
  });

  in.section("bodies");
  std::vector<World::Slot> slots(in.count(kMinSlotBytes));
  if (slots.size() > kMaxSlots) {
    in.fail(std::to_string(slots.size()) + " slots: at most " + std::to_string(kMaxSlots));
  }
  std::size_t live = 0, reusable = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    World::Slot& slot = slots[i];
    in.section("body " + std::to_string(i));
    slot.generation = in.u32();
    slot.alive = in.boolean();
    // A slot exists because a body was created in it, which gave it generation 1 or more.
    if (slot.generation == 0) in.fail("generation = 0: a slot's generation is at least 1");
    if (!slot.alive) {
      if (slot.generation != kRetiredGeneration) ++reusable;
      continue;
    }
    slot.body = readBody(in);
    if (slot.body.asleep_ && !settings.sleeping)
      in.fail("asleep = 1: sleeping is off in the settings");
    ++live;
  }
  in.section("free slots");
  std::vector<std::uint32_t> freeSlots(in.count(4));
  std::vector<bool> listed(slots.size(), false);
  for (std::uint32_t& index : freeSlots) {
    index = in.u32();
    if (index >= slots.size() || slots[index].alive || listed[index] ||
        slots[index].generation == kRetiredGeneration) {
      in.fail("index " + std::to_string(index) +
              ": must name a free slot whose generation can still grow, each once");
    }
    listed[index] = true;
  }
  if (freeSlots.size() != reusable) {
    in.fail(std::to_string(freeSlots.size()) + " listed, but " + std::to_string(reusable) +
            " slots are free and reusable");
  }

  StoredCollision stored = readCollision(in);
  const CollisionState& collision = stored.collision;
  in.section("");
  if (in.remaining() != 0) {
    in.fail(std::to_string(in.remaining()) + " bytes after the end of the state");
  }

  // Each live body and its collider must agree, and every collider must belong to one live body.
  in.section("collision");
  if (collision.colliders.size() != live) {
    in.fail(std::to_string(collision.colliders.size()) + " colliders for " + std::to_string(live) +
            " bodies");
  }
  for (std::uint32_t i = 0; i < slots.size(); ++i) {
    if (!slots[i].alive) continue;
    const Body& b = slots[i].body;
    in.section("body " + std::to_string(i));
    const ColliderRecord* c = findCollider(collision, b.collider_);
    if (c == nullptr) in.fail("collider = " + std::to_string(b.collider_) + ": no such collider");
    const bool matches = c->owner == ownerOf(i, slots[i].generation) &&
                         sameShape(c->shape, b.shape_) && samePose(c->localPose, b.colliderPose_) &&
                         c->isStatic == (b.type_ == BodyType::Static) &&
                         c->group == b.collisionGroup_ && c->mask == b.collisionMask_;
    if (!matches) {
      in.fail("collider = " + std::to_string(b.collider_) +
              ": its owner, shape, local pose, type or groups differ from the body's");
    }
    // The world moves a collider whenever it moves its body, the same way each time.
    checked(in, [&] {
      if (!samePose(c->worldPose,
                    collision::detail::checkedPose(b.pose(), "pose") * c->localPose)) {
        throw Error("collider = " + std::to_string(b.collider_) +
                    ": its world pose is not where the body's pose puts it");
      }
    });
  }
  in.section("");
  checked(in, [&] {
    collision::validate(collision);
    // The world only ever moves the margin within its bounds, and leaves the rest as built.
    const collision::CollisionSettings& contact = collision.contacts.settings;
    collision::detail::requireInRange(contact.speculativeMargin, World::kBaseSpeculativeMargin,
                                      World::kMaxSpeculativeMargin,
                                      "contacts.settings.speculative_margin");
    if (stored.matchDistance != kContactMatchDistance) {
      tumble::detail::throwField("contacts.settings.match_distance", stored.matchDistance,
                                 "the world never changes it from its default");
    }
    if (stored.matchAngle != kContactMatchAngle) {
      tumble::detail::throwField("contacts.settings.match_angle", stored.matchAngle,
                                 "the world never changes it from its default");
    }
    validate(stored.cache, collision.contacts.manifolds);
    std::vector<SlotState> slotStates;
    for (const World::Slot& slot : slots) slotStates.push_back({slot.generation, slot.alive});
    checkContactReferences(collision, stored.cache, slotStates);
  });

  // Everything that can fail does so before the world is touched: the collision import checks
  // its part in full and changes nothing when it throws, and what follows cannot throw.
  auto solver = std::make_unique<ImpulseSolver>();
  solver->setPasses(solverPasses);
  in.section("");
  checked(in, [&] { world.collision_.importState(collision); });
  world.contactCache_.restore(stored.cache);
  world.settings_ = settings;
  world.slots_ = std::move(slots);
  world.freeSlots_ = std::move(freeSlots);
  world.liveBodies_ = live;
  world.time_ = time;
  world.steps_ = steps;
  world.lastSubstep_ = lastSubstep;
  world.solvedPoints_ = static_cast<std::size_t>(solvedPoints);
  world.solverPasses_ = solverPasses;
  world.solver_ = std::move(solver);
  world.profile_ = StepProfile{};
  world.savedMotion_.clear();
  world.bodyBySlot_.clear();
}

}  // namespace tumble::detail
