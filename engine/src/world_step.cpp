// World::step as a table of contents: each stage is one call, timed into its own field of
// StepProfile, in the order docs/solver.md describes. A step that fails anywhere is undone.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <new>
#include <sstream>
#include <string>

#include "contact_solver.h"
#include "step_context.h"
#include "tumble/error.h"
#include "tumble/internal/assert.h"
#include "tumble/internal/validation.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// The processor's time-stamp counter where it has one: a read costs a few nanoseconds where the
// system clock's costs tens, and a step reads it some fifty times, which in a small scene was a
// sixth of the step. Its rate is learnt from the steady clock (TickRate).
std::uint64_t ticks() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_ia32_rdtsc();
#else
  return static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
#endif
}

// Milliseconds per tick, learnt on each thread from the steady clock. The clock's read costs tens
// of nanoseconds on a virtual machine, and two a step were a tenth of a lone spinning body's
// step, so a step reads it only while the rate is being learnt (the first half millisecond or so
// of steps) and then once in every span of kRefresh ticks, to sharpen the rate over a longer
// base.
class TickRate {
public:
  bool learnt() const { return msPerTick_ > 0.0; }

  // The clock read `time` at `now` ticks.
  void observe(std::uint64_t now, Clock::time_point time) {
    // A first reading, or a counter that went back (a thread moved to a lagging core): start over.
    if (!started_ || now <= originTicks_) {
      started_ = true;
      originTicks_ = lastTicks_ = now;
      originTime_ = time;
      return;
    }
    lastTicks_ = now;
    if (now - originTicks_ >= kLearn)
      msPerTick_ = millisecondsBetween(originTime_, time) / static_cast<double>(now - originTicks_);
  }

  double msPerTick(std::uint64_t now) {
    if (now < lastTicks_ || now - lastTicks_ >= kRefresh) observe(now, Clock::now());
    return msPerTick_;
  }

private:
  static constexpr std::uint64_t kLearn = std::uint64_t{1} << 20;    // about 0.5 ms at 2 GHz
  static constexpr std::uint64_t kRefresh = std::uint64_t{1} << 24;  // about 8 ms
  bool started_ = false;
  std::uint64_t originTicks_ = 0;
  std::uint64_t lastTicks_ = 0;
  Clock::time_point originTime_;
  double msPerTick_ = 0.0;
};

thread_local TickRate tickRate;

// Charges the ticks since its last charge to one stage, so each stage is timed by one line.
class StageClock {
public:
  explicit StageClock(StepProfile& profile) : profile_(profile), mark_(ticks()) {}
  void charge(double StepProfile::*stage) {
    const std::uint64_t now = ticks();
    // A thread moved to a core whose counter lags would read a negative span.
    if (now > mark_) profile_.*stage += static_cast<double>(now - mark_);
    mark_ = now;
  }

private:
  StepProfile& profile_;
  std::uint64_t mark_;
};

}  // namespace

void World::step(double dt) {
  if (!std::isfinite(dt) || dt <= 0.0 || dt > kMaxTimeStep) {
    std::ostringstream reason;
    reason << "a time step must be finite, greater than zero and at most " << kMaxTimeStep << " s";
    detail::throwField("dt", dt, reason.str());
  }
  const bool byClock = !tickRate.learnt();
  const Clock::time_point start = byClock ? Clock::now() : Clock::time_point{};
  const std::uint64_t startTicks = ticks();
  if (byClock) tickRate.observe(startTicks, start);
  // Each piece collides again, so a step of 1 s keeps its contacts as twenty of 50 ms would;
  // damping and sleeping see the whole step, so per-frame damping stays per call.
  const int pieces = static_cast<int>(std::ceil(dt / kLongestContactStep));
  // Everything the step may change, so that a refused step leaves no trace: the next steps then
  // run exactly as if it had never been called. The collision world keeps the contact state one
  // update deep, which is all a step in one piece needs; a step in several is copied.
  saveMotion();
  collision_.markUndoPoint();
  contactCache_.markUndoPoint();
  if (pieces > 1) {
    collision_.saveContactState(savedContacts_);
    contactCache_.save(savedCache_);
  }
  const StepWarnings savedWarnings = warnings_;
  const std::size_t savedPoints = solvedPoints_;
  const double savedSubstep = lastSubstep_;
  bool collidersMoved = false;  // a step in pieces moves the colliders between them
  const auto undo = [&] {
    restoreMotion();
    if (collidersMoved) syncColliderPoses();
    // The two are updated together (updateContacts), so each keeps the one update of a step in
    // one piece; an update that threw counts for neither, or for the collision world alone.
    const bool collisionBack = collision_.undoToMark();
    const bool cacheBack = contactCache_.undoToMark();
    if (!collisionBack || !cacheBack) {
      TUMBLE_ASSERT(pieces > 1);  // only a step in pieces updates more than once
      collision_.restoreContactState(savedContacts_);
      contactCache_.restore(savedCache_);
    }
    solver_->setPasses(solverPasses_);
    warnings_ = savedWarnings;
    solvedPoints_ = savedPoints;
    lastSubstep_ = savedSubstep;
  };
  StepProfile profile;
  try {
    warnings_ = {};
    for (int piece = 0; piece < pieces; ++piece) {
      if (piece > 0) {
        checkFinite();  // before the colliders take the poses, so the message names the body
        syncColliderPoses();
        collidersMoved = true;
      }
      stepPiece(detail::StepContext(settings_, dt / pieces), profile);
    }
    StageClock clock(profile);
    applyDamping(dt);
    sendRestingIslandsToSleep(dt);
    checkFinite();
    clock.charge(&StepProfile::finalizeBodies);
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
  StageClock tail(profile);
  // The solver alternates its sweep direction and point order by a pass counter that runs on
  // from step to step, so that counter is world state: a refused step winds it back and a
  // snapshot keeps it.
  solverPasses_ = solver_->passes();
  clearForces();
  // Colliders follow their bodies at once, so that ray casts between steps see current poses.
  syncColliderPoses();
  time_ += dt;
  ++steps_;
  tail.charge(&StepProfile::finalizeBodies);
  const std::uint64_t endTicks = ticks();
  const double stepTicks = endTicks > startTicks ? static_cast<double>(endTicks - startTicks) : 0.0;
  double msPerTick = 0.0;
  if (byClock) {
    const Clock::time_point end = Clock::now();
    tickRate.observe(endTicks, end);
    profile.total = millisecondsBetween(start, end);
    // While the rate is learnt, the stages get their shares of the clock's whole step.
    if (stepTicks > 0.0) msPerTick = profile.total / stepTicks;
  } else {
    msPerTick = tickRate.msPerTick(endTicks);
    profile.total = stepTicks * msPerTick;
  }
  for (const StepProfile::Stage& stage : StepProfile::kStages) profile.*stage.ms *= msPerTick;
  profile_ = profile;
}

// One piece of a step: collide, prepare the contacts, then substeps of integrate, solve, move and
// relax (docs/solver.md). The world inverse inertia is refreshed wherever the orientation changes
// (integratePositions, creation, setPose), so it always matches it.
void World::stepPiece(const detail::StepContext& step, StepProfile& profile) {
  StageClock clock(profile);
  collide(step.dt);
  clock.charge(&StepProfile::collide);

  prepareContacts(step.h);
  // The solver never reads a body that no contact point touches, so such a body moves once over
  // the whole step, before the substeps move the rest.
  const int substeps = markFreeBodies() ? step.substeps : 0;
  clock.charge(&StepProfile::prepareContacts);

  detail::ImpulseSolver& solver = *solver_;
  const bool contacts = solvedPoints_ > 0;
  if (contacts && step.softStep) {
    solver.resolveImpacts(step.h);
    clock.charge(&StepProfile::restitution);
  }
  integrateFreeBodies(step.dt);
  clock.charge(&StepProfile::integratePositions);

  for (int i = 0; i < substeps; ++i) {
    integrateVelocities(step.h);
    clock.charge(&StepProfile::integrateVelocities);
    if (contacts) {
      solver.warmStart();
      clock.charge(&StepProfile::warmStart);
      for (int k = 0; k < step.iterations; ++k) solver.solve(step.h, true);
      for (int k = 0; k < step.iterations; ++k) solver.solvePush(step.h, k == 0);
      clock.charge(&StepProfile::solve);
    }
    integratePositions(step.h);
    if (contacts) solver.applyPush(step.h);
    clock.charge(&StepProfile::integratePositions);
    if (contacts && step.softStep) {
      solver.resolveImpacts(step.h);
      clock.charge(&StepProfile::restitution);
      for (int k = 0; k < step.relaxIterations; ++k) solver.solve(step.h, false);
      clock.charge(&StepProfile::relax);
    }
  }
  if (contacts) {
    solver.storeImpulses();
    clock.charge(&StepProfile::storeImpulses);
  }
}

void World::collide(double dt) {
  reachSpeculativeMargin(dt);
  updateContacts();
  warnings_.pairsLimited |= collision_.budget().pairsLimited;
  warnings_.manifoldsLimited |= collision_.budget().manifoldsLimited;
  wakeTouchedIslands();
}

void World::prepareContacts(double h) {
  bodyBySlot_.assign(slots_.size(), nullptr);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].alive) bodyBySlot_[i] = &slots_[i].body;
  }
  lastSubstep_ = h;
  solver_->prepare(collision_.manifolds(), contactCache_.memories(), bodyBySlot_, settings_, h);
  solvedPoints_ = solver_->pointCount();
}

// Contacts must be found before the surfaces meet, or a fast body passes through a thin one in a
// single step: each collider declares how far it can travel in this step, and each pair's margin
// covers how far its two bodies can close on each other (CollisionWorld::setSpeculativeMotion).
// A margin shared by the whole world would follow its fastest body: a pile being poured would
// then give every pair of falling neighbours a margin of a whole step's fall, and build thousands
// of manifolds between bodies that fall together and never meet.
void World::reachSpeculativeMargin(double dt) {
  // Capped: past it (95 m/s at 60 Hz) a body's margin would pull every pair around it into the
  // narrowphase, and a body that fast needs continuous collision instead. Such bodies are
  // counted, so that a missed contact is reported rather than silent.
  const double coveredSpeed = (kMaxSpeculativeMargin - kBaseSpeculativeMargin) / (1.25 * dt);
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
    // A quarter over the speed at the step's start, for what the step's forces add. A body whose
    // velocity is no longer finite moves nowhere here: checkFinite refuses the step and names it.
    if (!std::isfinite(speed)) {
      collision_.setSpeculativeMotion(b.collider_, Vec3::Zero(), 0.0);
      continue;
    }
    const double share = 1.25 * dt * (speed > coveredSpeed ? coveredSpeed / speed : 1.0);
    collision_.setSpeculativeMotion(b.collider_, share * b.linearVelocity_,
                                    share * b.angularVelocity_.norm() * reach);
  }
  // A step taken in pieces counts a body once, not once a piece.
  warnings_.fastBodies = std::max(warnings_.fastBodies, fastBodies);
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
      if (moved < kMaxCoordinate)
        cause = "it left the world: destroy it, or give it something to land on";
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

}  // namespace tumble
