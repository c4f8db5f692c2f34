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
#include "tumble/error.h"
#include "tumble/internal/validation.h"

namespace tumble {

using collision::detail::requireFinite;
using collision::detail::requireInRange;
using collision::detail::requireNonNegative;
using collision::detail::requirePosition;
using collision::detail::requirePositive;
using collision::detail::requireUnitQuaternion;

void validate(const WorldSettings& settings) {
  requireFinite(settings.gravity, "gravity");
  if (settings.substeps < 1 || settings.substeps > kMaxSubsteps) {
    detail::throwField("substeps", settings.substeps,
                       "must be a whole number from 1 to " + std::to_string(kMaxSubsteps));
  }
  if (settings.iterations < 1 || settings.iterations > 1000) {
    detail::throwField("iterations", settings.iterations, "must be a whole number from 1 to 1000");
  }
  if (settings.relaxIterations < 0 || settings.relaxIterations > 1000) {
    detail::throwField("relax_iterations", settings.relaxIterations, "must be a whole number from 0 to 1000");
  }
  requirePositive(settings.contactHertz, "contact_hertz");
  requirePositive(settings.contactDampingRatio, "contact_damping_ratio");
  requirePositive(settings.maxPushVelocity, "max_push_velocity");
  requireInRange(settings.baumgarte, 0.0, 1.0, "baumgarte");
  requireNonNegative(settings.linearSlop, "linear_slop");
  requireNonNegative(settings.restitutionThreshold, "restitution_threshold");
  requirePositive(settings.sleepLinearSpeed, "sleep_linear_speed");
  requirePositive(settings.sleepAngularSpeed, "sleep_angular_speed");
  requirePositive(settings.sleepTime, "sleep_time");
  if (settings.splittingAxes) {
    const SplittingAxes& axes = *settings.splittingAxes;
    std::array<bool, 3> seen{};
    for (int axis : axes) {
      if (axis < 0 || axis > 2 || seen[static_cast<std::size_t>(axis)]) {
        throw Error("splitting_axes: must be an ordering of 0, 1 and 2, each once");
      }
      seen[static_cast<std::size_t>(axis)] = true;
    }
  }
}

World::World(const WorldSettings& settings)
    : settings_(settings), solver_(std::make_unique<detail::ImpulseSolver>()) {
  validate(settings_);
}

World::~World() = default;

void World::setSettings(const WorldSettings& settings) {
  validate(settings);
  // Sleeping bodies were judged at rest under the old gravity and with sleeping on.
  const bool wakeAll = !settings.sleeping || settings.gravity != settings_.gravity;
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
    detail::throwField("body id", value.str(), "no such body in this world (never created, or destroyed)");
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
  Vec3 newForce = b.force_, newTorque = b.torque_;
  accumulate(newForce, force, "force");
  accumulate(newTorque, (worldPoint - b.position_).cross(force), "force");
  b.force_ = newForce;
  b.torque_ = newTorque;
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
  Vec3 linear = b.linearVelocity_, angular = b.angularVelocity_;
  accumulate(linear, b.inverseMass_ * impulse, "impulse");
  accumulate(angular, b.inverseInertiaWorld_ * (worldPoint - b.position_).cross(impulse), "impulse");
  b.linearVelocity_ = linear;
  b.angularVelocity_ = angular;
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

void World::step(double dt) {
  if (!std::isfinite(dt) || dt <= 0.0 || dt > kMaxTimeStep) {
    std::ostringstream reason;
    reason << "a time step must be finite, greater than zero and at most " << kMaxTimeStep << " s";
    detail::throwField("dt", dt, reason.str());
  }
  // Everything the step may change, so that a refused step leaves no trace: the next steps then
  // run exactly as if it had never been called.
  saveMotion();
  collision_.saveContactState(savedContacts_);
  const StepProfile savedProfile = profile_;
  const StepWarnings savedWarnings = warnings_;
  const std::size_t savedPoints = solvedPoints_;
  const double savedSubstep = lastSubstep_;
  bool collidersMoved = false;  // a step in pieces moves the colliders between them
  const auto undo = [&] {
    restoreMotion();
    if (collidersMoved) syncColliderPoses();
    collision_.restoreContactState(savedContacts_);
    solver_->setPasses(solverPasses_);
    profile_ = savedProfile;
    warnings_ = savedWarnings;
    solvedPoints_ = savedPoints;
    lastSubstep_ = savedSubstep;
  };
  try {
    // Each piece collides again, so a step of 1 s keeps its contacts as twenty of 50 ms would;
    // damping and sleeping see the whole step, so per-frame damping stays per call.
    const int pieces = static_cast<int>(std::ceil(dt / kLongestContactStep));
    warnings_ = {};
    StepProfile total;
    for (int piece = 0; piece < pieces; ++piece) {
      if (piece > 0) {
        checkFinite();  // before the colliders take the poses, so the message names the body
        syncColliderPoses();
        collidersMoved = true;
      }
      solveStep(dt / pieces);
      total.collide += profile_.collide;
      total.prepare += profile_.prepare;
      total.integrate += profile_.integrate;
      total.solve += profile_.solve;
      total.relax += profile_.relax;
      total.total += profile_.total;
    }
    profile_ = total;
    applyDamping(dt);
    sendRestingIslandsToSleep(dt);
    checkFinite();
  } catch (const Error&) {
    undo();
    throw;
  } catch (const std::bad_alloc&) {
    // Refused like an overflow: a caller can free memory or shrink the scene and step again.
    undo();
    throw Error("step: ran out of memory (" + std::to_string(liveBodies_) +
                " bodies); the world was left as it was");
  } catch (const std::exception& e) {
    undo();
    throw Error(std::string("step: ") + e.what() + "; the world was left as it was");
  }
  solverPasses_ = solver_->passes();
  clearForces();
  // Colliders follow their bodies at once, so that ray casts between steps see current poses.
  syncColliderPoses();
  time_ += dt;
  ++steps_;
}

void World::syncColliderPoses() {
  for (const Slot& slot : slots_) {
    if (slot.alive && slot.body.type_ != BodyType::Static) {
      collision_.setBodyPose(slot.body.collider_, slot.body.pose());
    }
  }
}

void World::updateContacts() { collision_.update(); }

// Contacts must be found before the surfaces meet, or a fast body passes through a thin one in a
// single step: the margin covers how far any point of any body can travel in this step.
void World::reachSpeculativeMargin(double dt) {
  // Capped: past it (95 m/s at 60 Hz) the margin would pull every pair of a scene into the
  // narrowphase, and a body that fast needs continuous collision instead. Such bodies are
  // counted, so that a missed contact is reported rather than silent.
  const double coveredSpeed = (kMaxSpeculativeMargin - kBaseSpeculativeMargin) / (1.25 * dt);
  double fastest = 0.0;
  std::size_t fastBodies = 0;
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    const Slot& slot = slots_[i];
    if (!slot.alive || slot.body.type_ == BodyType::Static) continue;
    const Body& b = slot.body;
    const collision::Aabb box = collision_.worldAabb(b.collider_);
    const double reach = 0.5 * (box.max - box.min).norm();
    const double speed = b.linearVelocity_.norm() + b.angularVelocity_.norm() * reach;
    if (speed > coveredSpeed) {
      ++fastBodies;
      if (speed > warnings_.fastestSpeed) {
        warnings_.fastestSpeed = speed;
        warnings_.fastestBody = BodyId{i, slot.generation};
      }
    }
    fastest = std::max(fastest, speed);
  }
  // A step taken in pieces counts a body once, not once a piece.
  warnings_.fastBodies = std::max(warnings_.fastBodies, fastBodies);
  collision::CollisionSettings settings = collision_.settings();
  const double wanted = std::min(1.25 * fastest * dt + kBaseSpeculativeMargin, kMaxSpeculativeMargin);
  if (std::abs(wanted - settings.speculativeMargin) > 0.25 * settings.speculativeMargin) {
    settings.speculativeMargin = wanted;
    collision_.setSettings(settings);
  }
}

std::vector<World::ContactEvent> World::contactEvents(ContactEventKind kind) const {
  const std::vector<collision::ContactPair>& pairs =
      kind == ContactEventKind::Begin     ? collision_.beginEvents()
      : kind == ContactEventKind::Persist ? collision_.persistEvents()
                                          : collision_.endEvents();
  std::vector<ContactEvent> events;
  events.reserve(pairs.size());
  const std::span<const collision::Manifold> manifolds = collision_.manifolds();
  for (const collision::ContactPair& pair : pairs) {
    ContactEvent event{bodyOf(pair.ownerA), bodyOf(pair.ownerB)};
    // Manifolds are sorted by collider pair, so the live one for this pair is found by bisection.
    const auto it = std::lower_bound(
        manifolds.begin(), manifolds.end(), pair, [](const collision::Manifold& m, const collision::ContactPair& p) {
          return std::pair(m.a, m.b) < std::pair(p.a, p.b);
        });
    if (kind != ContactEventKind::End && it != manifolds.end() && it->a == pair.a && it->b == pair.b) {
      event.normal = it->normal;
      for (const collision::ContactPoint& point : it->contacts()) {
        event.point += point.position / double(it->pointCount);
        if (lastSubstep_ > 0.0) event.normalForce += point.normalImpulse / lastSubstep_;
      }
    }
    events.push_back(event);
  }
  return events;
}

std::optional<World::RayHit> World::rayCast(const Vec3& origin, const Vec3& direction,
                                            double maxDistance, std::uint32_t mask) const {
  const std::optional<collision::RayHit> hit = collision_.rayCast(origin, direction, maxDistance, mask);
  if (!hit) return std::nullopt;
  return RayHit{bodyOf(hit->owner), hit->point, hit->normal, hit->distance, hit->startedInside};
}

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point& mark) {
  const Clock::time_point now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - mark).count();
  mark = now;
  return ms;
}

}  // namespace

// One piece of a step: collide, prepare the contacts, then substeps of integrate, solve, move and
// relax (docs/solver.md). The world inverse inertia is refreshed wherever the orientation changes
// (integratePositions, creation, setPose), so it always matches it.
void World::solveStep(double dt) {
  StepProfile profile;
  Clock::time_point mark = Clock::now();
  const Clock::time_point start = mark;

  reachSpeculativeMargin(dt);
  updateContacts();
  warnings_.pairsLimited |= collision_.budget().pairsLimited;
  warnings_.manifoldsLimited |= collision_.budget().manifoldsLimited;
  wakeTouchedIslands();
  profile.collide = millisecondsSince(mark);

  bodyBySlot_.assign(slots_.size(), nullptr);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].alive) bodyBySlot_[i] = &slots_[i].body;
  }
  const double h = dt / settings_.substeps;
  lastSubstep_ = h;
  detail::ImpulseSolver& solver = *solver_;
  solver.prepare(collision_.manifolds(), bodyBySlot_, settings_, h);
  solvedPoints_ = solver.pointCount();
  profile.prepare = millisecondsSince(mark);

  const bool soft = settings_.contactSolver == ContactSolver::SoftStep;
  const bool anyContacts = solvedPoints_ > 0;
  if (anyContacts && soft) solver.resolveImpacts(h);
  // The solver never reads a body that no contact point touches, so such a body can move once
  // over the whole step, before the substeps move the rest.
  const int substeps = markFreeBodies() ? settings_.substeps : 0;
  integrateFreeBodies(dt);
  profile.integrate += millisecondsSince(mark);
  for (int i = 0; i < substeps; ++i) {
    integrateVelocities(h);
    profile.integrate += millisecondsSince(mark);
    if (anyContacts) {
      solver.warmStart();
      for (int k = 0; k < settings_.iterations; ++k) solver.solve(h, true);
      for (int k = 0; k < settings_.iterations; ++k) solver.solvePush(h, k == 0);
    }
    profile.solve += millisecondsSince(mark);
    integratePositions(h);
    if (anyContacts) solver.applyPush(h);
    profile.integrate += millisecondsSince(mark);
    if (anyContacts && soft) {
      solver.resolveImpacts(h);
      for (int k = 0; k < settings_.relaxIterations; ++k) solver.solve(h, false);
    }
    profile.relax += millisecondsSince(mark);
  }
  if (anyContacts) solver.storeImpulses();
  profile.relax += millisecondsSince(mark);
  profile.total = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  profile_ = profile;
}

void World::integrateVelocities(double h) {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = slots_[i];
    Body& b = slot.body;
    if (!slot.alive || !b.isDynamic() || b.asleep_ || freeBody_[i]) continue;
    b.linearVelocity_ += h * (b.inverseMass_ * b.force_ + b.gravityScale_ * settings_.gravity);
    b.angularVelocity_ += h * (b.inverseInertiaWorld_ * b.torque_);
    if (settings_.angularIntegrator == AngularIntegrator::ImplicitGyroscopic && !b.isotropic_) {
      b.angularVelocity_ =
          implicitGyroscopicStep(b.orientation_, b.principalInertia_, b.angularVelocity_, h);
    }
  }
}

void World::integratePositions(double h) {
  const AngularIntegrator integrator = settings_.angularIntegrator;
  const bool splits =
      integrator == AngularIntegrator::Symplectic2 || integrator == AngularIntegrator::Symplectic4;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& slot = slots_[i];
    Body& b = slot.body;
    if (!slot.alive || b.type_ == BodyType::Static || b.asleep_ || freeBody_[i]) continue;
    b.position_ += h * b.linearVelocity_;
    if (splits && b.isDynamic() && !b.isotropic_) {
      const int order = integrator == AngularIntegrator::Symplectic4 ? 4 : 2;
      const SplittingAxes axes =
          settings_.splittingAxes.value_or(defaultSplittingAxes(b.principalInertia_, order));
      splitFreeRotation(b.orientation_, b.angularVelocity_, b.principalInertia_, h, order, axes);
    } else {
      b.orientation_ =
          integrateOrientation(b.orientation_, b.angularVelocity_, h, settings_.rotationUpdate);
    }
    if (!b.isotropic_) b.refreshWorldInertia();
  }
}

// A body that no contact point touches at the start of the step (the speculative margin has
// already reached as far as it can travel) feels only gravity and its applied force and torque.
// Under the splitting integrators it skips the substeps: the Tutorial and ImplicitGyroscopic
// settings keep the chapter's substepped scheme for every body.
bool World::markFreeBodies() {
  const AngularIntegrator integrator = settings_.angularIntegrator;
  const bool splits =
      integrator == AngularIntegrator::Symplectic2 || integrator == AngularIntegrator::Symplectic4;
  freeBody_.assign(slots_.size(), 0);
  if (splits) {
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const Body& b = slots_[i].body;
      freeBody_[i] = slots_[i].alive && b.isDynamic() && !b.asleep_;
    }
    for (const collision::Manifold& m : collision_.manifolds()) {
      if (m.pointCount == 0) continue;
      freeBody_[static_cast<std::size_t>(m.ownerA >> 32)] = 0;
      freeBody_[static_cast<std::size_t>(m.ownerB >> 32)] = 0;
    }
  }
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Body& b = slots_[i].body;
    if (slots_[i].alive && b.type_ != BodyType::Static && !b.asleep_ && !freeBody_[i]) return true;
  }
  return false;
}

// The linear motion is the substeps' own, in closed form: n substeps of v += h a, x += h v give
// x += dt v + a dt^2 (n + 1) / 2n. The exact dt^2 / 2 would be better alone, but a body moves
// in and out of contact, and each switch between the two would shift its energy by h v a: an
// elastic ball would gain about 0.7% of its height a bounce. The rotation is one step of the
// free-flight method, with any torque as a half kick on either side (world L gains dt tau).
void World::integrateFreeBodies(double dt) {
  const double n = settings_.substeps;
  const double drift = 0.5 * dt * dt * (n + 1.0) / n;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (!freeBody_[i]) continue;
    Body& b = slots_[i].body;
    const Vec3 acceleration = b.inverseMass_ * b.force_ + b.gravityScale_ * settings_.gravity;
    b.position_ += dt * b.linearVelocity_ + drift * acceleration;
    b.linearVelocity_ += dt * acceleration;
    const bool torqued = !b.torque_.isZero(0.0);
    const Vec3 halfKick = 0.5 * dt * b.torque_;
    if (torqued) b.angularVelocity_ += b.inverseInertiaWorld_ * halfKick;
    if (b.isotropic_) {
      b.orientation_ =
          integrateOrientation(b.orientation_, b.angularVelocity_, dt, settings_.rotationUpdate);
    } else {
      integrateFreeRotation(b.orientation_, b.angularVelocity_, b.principalInertia_, dt);
      b.refreshWorldInertia();
    }
    if (torqued) b.angularVelocity_ += b.inverseInertiaWorld_ * halfKick;
  }
}

void World::applyDamping(double dt) {
  for (Slot& slot : slots_) {
    Body& b = slot.body;
    if (!slot.alive || !b.isDynamic()) continue;
    b.linearVelocity_ *= dampingFactor(settings_.dampingModel, b.linearDamping_, dt);
    b.angularVelocity_ *= dampingFactor(settings_.dampingModel, b.angularDamping_, dt);
  }
}

void World::saveMotion() {
  savedMotion_.resize(slots_.size());
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Body& b = slots_[i].body;
    savedMotion_[i] = {b.position_,    b.linearVelocity_, b.angularVelocity_,
                       b.orientation_, b.asleep_,         b.restingTime_};
  }
}

void World::restoreMotion() {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Body& b = slots_[i].body;
    const MotionState& saved = savedMotion_[i];
    b.position_ = saved.position;
    b.linearVelocity_ = saved.linearVelocity;
    b.angularVelocity_ = saved.angularVelocity;
    b.orientation_ = saved.orientation;
    b.asleep_ = saved.asleep;
    b.restingTime_ = saved.restingTime;
    if (slots_[i].alive) b.refreshWorldInertia();
  }
}

// The solver alternates its sweep direction and point order by a pass counter that runs on from
// step to step, so that counter is world state: a refused step winds it back and a snapshot keeps
// it. It advances once per solve() and storeImpulses() call; this counts the calls solveStep
// makes, and the snapshot tests fail if the two ever disagree.
void World::checkFinite() const {
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    const Body& b = slots_[i].body;
    if (!slots_[i].alive) continue;
    const char* what = nullptr;
    // Velocities first: a runaway velocity is the cause, a runaway position its consequence.
    const char* cause = "forces, impulses or velocities too large";
    if (!b.linearVelocity_.allFinite()) what = "a non-finite linear velocity";
    else if (!b.angularVelocity_.allFinite()) what = "a non-finite angular velocity";
    else if (!b.position_.allFinite()) what = "a non-finite position";
    else if (b.position_.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      what = "a position beyond the world's bounds (1e7 m on an axis)";
      // A body that crossed the edge from near it (one falling forever) merely left the world;
      // one that crossed the whole world in a step was thrown by something too large.
      const double moved = (b.position_ - savedMotion_[i].position).cwiseAbs().maxCoeff();
      if (moved < kMaxCoordinate) cause = "it left the world: destroy it, or give it something to land on";
    } else if (!b.orientation_.coeffs().allFinite()) what = "a non-finite orientation";
    if (what) {
      std::ostringstream message;
      message << "step: body '" << b.name_ << "' (index " << i << ") would get " << what << " ("
              << cause << "); the world was left as it was, forces added for this step included"
              << " (clearForces drops them)";
      throw Error(message.str());
    }
  }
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
