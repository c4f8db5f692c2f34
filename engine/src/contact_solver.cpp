#include "contact_solver.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "tumble/integrators.h"
#include "tumble/internal/assert.h"
#include "tumble/internal/capacity.h"
#include "tumble/internal/solver_lanes.h"

namespace tumble::detail {
namespace {

constexpr double kMaxHertzPerSubstepRate = 0.125;
// The largest ratio of a loaded row's spring mass to its own effective mass. One pass per
// substep bounds it like the frequency cap above (measured over 20 s, the floor's rows then
// stiffened too: at 2 and 2.25 the 55-cube pyramid stands within 1.5 mm; at 2.5 a cube of it
// moves 8 mm, at 3 the 100 kg cube walks 56 mm off a 1 kg one, at 4 the pyramid moves 35 mm).
constexpr double kMaxLoadStiffening = 2.0;
// A point whose friction impulse is below this share of its bound holds (it sticks); at the
// bound it slides, to rounding.
constexpr double kHeldShare = 1.0 - 1e-6;
// A sticking point's drift is pulled back at this share of its contact's bias rate. At the whole
// rate a light cube under a heavy one, set turning, still turned at 0.085 rad/s after 30 s, and
// at three quarters at 2e-3; at a half it comes to rest as before (docs/solver.md, section 2d).
constexpr double kAnchorShare = 0.5;
// The share of maxPushVelocity an overlap may still push out through the real velocities (see
// splitDepth()).
constexpr double kShallowPushShare = 0.125;

// Mixing rules: friction as the geometric mean (a frictionless surface makes any pair slide),
// restitution as the maximum (a rubber ball bounces on concrete). Most pairs share one friction
// coefficient, which is its own geometric mean to the last bit: the root of a square is exact in
// binary floating point unless the square underflows.
double mixFriction(double a, double b) { return a == b && a > 0x1p-500 ? a : std::sqrt(a * b); }
double mixRestitution(double a, double b) { return std::max(a, b); }
// The softer surface decides how far the load shifts ahead of the contact.
double mixRollingResistance(double a, double b) { return std::max(a, b); }

// The constraints are built in level order, which reaches the manifolds, and their memories in
// the contact cache, in an order no hardware prefetcher follows: in a pile of a thousand balls
// the first read of each memory missed the cache, a quarter of building its constraint, so they
// are asked for a few constraints ahead. What a constraint reads of either opens it: the pair,
// the normal, the first points. (Asking ahead for the bodies, or for the memories that
// storeImpulses writes, measured no cheaper.)
constexpr std::size_t kPrefetchAhead = 4;
constexpr std::size_t kPrefetchBytes = 256;

template <class T>
void prefetchOpening(const T* object) {
#if defined(__GNUC__)
  const char* bytes = reinterpret_cast<const char*>(object);
  for (std::size_t offset = 0; offset < kPrefetchBytes && offset < sizeof(T); offset += 64)
    __builtin_prefetch(bytes + offset);
#else
  (void)object;
#endif
}

// I_w^-1 x. An isotropic body's world inverse inertia is c 1, whose product is c x: the same
// value, less the additions of zeros (which can only turn a component of -0 into +0).
Vec3 turnPerImpulse(const Body& body, const Vec3& x) {
  if (!body.isDynamic()) return Vec3::Zero();
  if (body.hasIsotropicInertia()) return body.inverseInertiaBody().x() * x;
  return body.inverseInertiaWorld() * x;
}

// The angular parts of a row along `direction` at lever arms `leverA`, `leverB`.
ImpulseSolver::Row makeRow(const Body& a, const Body& b, const Vec3& leverA, const Vec3& leverB,
                           const Vec3& direction) {
  ImpulseSolver::Row row;
  row.crossA = leverA.cross(direction);
  row.crossB = leverB.cross(direction);
  row.angularA = turnPerImpulse(a, row.crossA);
  row.angularB = turnPerImpulse(b, row.crossB);
  return row;
}

double angularEffectiveMass(const Body& a, const Body& b, const Vec3& axis) {
  const double k =
      axis.dot(a.inverseInertiaWorld() * axis) + axis.dot(b.inverseInertiaWorld() * axis);
  return k > 0.0 ? 1.0 / k : 0.0;
}

double effectiveMass(const Body& a, const Body& b, const Vec3& leverA, const Vec3& leverB,
                     const Vec3& direction) {
  const Vec3 ra = leverA.cross(direction), rb = leverB.cross(direction);
  const double k = a.inverseMass() + b.inverseMass() + ra.dot(a.inverseInertiaWorld() * ra) +
                   rb.dot(b.inverseInertiaWorld() * rb);
  return k > 0.0 ? 1.0 / k : 0.0;
}

// The same mass from a row already made, whose angular parts hold the inertia products.
double rowMass(const Body& a, const Body& b, const ImpulseSolver::Row& row) {
  const double k = a.inverseMass() + b.inverseMass() + row.crossA.dot(row.angularA) +
                   row.crossB.dot(row.angularB);
  return k > 0.0 ? 1.0 / k : 0.0;
}

Vec3 relativeVelocity(const Body& a, const Body& b, const Vec3& leverA, const Vec3& leverB) {
  return b.linearVelocity() + b.angularVelocity().cross(leverB) - a.linearVelocity() -
         a.angularVelocity().cross(leverA);
}

// What gravity alone does to B's velocity relative to A's, per second.
Vec3 relativeGravity(const Body& a, const Body& b, const Vec3& gravity) {
  const Vec3 accelerationA = a.isDynamic() ? Vec3(a.gravityScale() * gravity) : Vec3::Zero();
  const Vec3 accelerationB = b.isDynamic() ? Vec3(b.gravityScale() * gravity) : Vec3::Zero();
  return accelerationB - accelerationA;
}

// The normal speed at which the surfaces met (or will meet). A contact found at separation s
// (negative: already overlapping) is not at the surface: under the bodies' relative gravity the
// speed there differs from the speed now. Free flight conserves energy: v_impact^2 = v^2 - 2 a s
// for a relative normal acceleration a.
double impactSpeed(double normalAcceleration, double normalVelocity, double separation) {
  if (normalVelocity >= 0.0) return normalVelocity;
  const double squared = normalVelocity * normalVelocity - 2.0 * normalAcceleration * separation;
  return -std::sqrt(std::max(squared, 0.0));
}

// The one mass both friction rows of a point use: 1 / the largest eigenvalue of the tangent
// block of the inverse effective mass, K = [[k11, k12], [k12, k22]]. One scalar keeps the
// increment -m v_t parallel to the slip, so a sliding point is slowed exactly against its slip
// in any direction (the diagonal masses k11^-1, k22^-1 differ under a box's corner and would
// steer a slide sideways), and the largest eigenvalue makes it an under-relaxed step of the
// coupled 2x2 block, which never overshoots while sticking.
double frictionMass(const Body& a, const Body& b, const ImpulseSolver::Row& first,
                    const ImpulseSolver::Row& second) {
  const double linear =
      (a.isDynamic() ? a.inverseMass() : 0.0) + (b.isDynamic() ? b.inverseMass() : 0.0);
  const double k11 = linear + first.crossA.dot(first.angularA) + first.crossB.dot(first.angularB);
  const double k22 =
      linear + second.crossA.dot(second.angularA) + second.crossB.dot(second.angularB);
  const double k12 = first.crossA.dot(second.angularA) + first.crossB.dot(second.angularB);
  // A plain root: the entries are inverse masses and inertias, whose squares neither overflow
  // nor underflow, and std::hypot's guards against both were a fortieth of a pyramid's step.
  const double halfGap = 0.5 * (k11 - k22);
  const double largest = 0.5 * (k11 + k22) + std::sqrt(halfGap * halfGap + k12 * k12);
  return largest > 0.0 ? 1.0 / largest : 0.0;
}

}  // namespace

Softness makeSoftness(double hertz, double dampingRatio, double h) {
  if (hertz == 0.0) return {0.0, 1.0, 0.0};
  const double omega = 2.0 * std::numbers::pi * hertz;
  const double a1 = 2.0 * dampingRatio + h * omega;
  const double a2 = h * omega * a1;
  const double a3 = 1.0 / (1.0 + a2);
  return {omega / a1, a2 * a3, a3};
}

Softness scaleSpringMass(const Softness& softness, double ratio) {
  // A rigid row (no leak) has no spring to stiffen.
  if (softness.impulseScale == 0.0 || ratio == 1.0) return softness;
  const double a2 = ratio * softness.massScale / softness.impulseScale;
  const double a3 = 1.0 / (1.0 + a2);
  return {softness.biasRate, a2 * a3, a3};
}

Softness ImpulseSolver::loadSoftness(const Softness& softness, double mass, double impulse,
                                     double h) const {
  // A row settles where its spring carries its load: W / (m_s omega^2) deep for a spring mass
  // m_s. With the row's own effective mass as m_s, a light body under a heavy one gives way by
  // the ratio of their masses; the load's own mass, W / g, would make every loaded contact settle
  // g / omega^2 deep, but only a bounded share of it keeps one pass per substep stable.
  const double g = gravityNorm_;
  if (!(mass > 0.0) || !(g > 0.0) || !(impulse > 0.0)) return softness;
  const double loadMass = impulse / (h * g);
  return scaleSpringMass(softness, std::clamp(loadMass / mass, 1.0, kMaxLoadStiffening));
}

void ImpulseSolver::prepare(std::span<const collision::Manifold> manifolds,
                            std::span<ManifoldMemory> memories, std::span<Body* const> bodies,
                            const WorldSettings& settings, double h) {
  TUMBLE_ASSERT(memories.size() == manifolds.size());
  settings_ = settings;
  gravityNorm_ = settings.gravity.norm();
  passAtPrepare_ = pass_;
  bodies_ = bodies;
  movingSlots_.clear();
  constraints_.clear();
  pushable_.clear();
  pointCount_ = 0;
  anyRestitution_ = false;
  if (manifolds.empty()) {
    // Nothing touches: no pass runs, and what else reads the solver (the impulses stored, the
    // sweep) finds these empty. A lone body's step paid a seventh of its cost here otherwise.
    points_.clear();
    levelOrder_.clear();
    levelEnd_.clear();
    sweep_.clear();
    batchesUsed_ = 0;
    lanePointsUsed_ = 0;
    return;
  }
  // One Gauss-Seidel iteration per substep keeps a stack of springs stable only while omega h
  // stays below about 0.9 (measured: a 55-cube pyramid holds at omega h = 0.79 and 0.92 and
  // collapses at 1.05 and 1.18), so the spring may be at most an eighth of the substep rate.
  contactSoftness_ = makeSoftness(std::min(settings.contactHertz, kMaxHertzPerSubstepRate / h),
                                  settings.contactDampingRatio, h);
  // Against an immovable body the whole effective mass is on one side, so the same spring is
  // half as stiff for the pair: doubling the rate keeps ground contacts as firm as the rest.
  staticSoftness_ =
      makeSoftness(std::min(2.0 * settings.contactHertz, 2.0 * kMaxHertzPerSubstepRate / h),
                   settings.contactDampingRatio, h);
  const double splitContact = splitDepth(contactSoftness_, h);
  const double splitStatic = splitDepth(staticSoftness_, h);
  push_.assign(bodies.size(), Push{});
  starts_.assign(bodies.size(), Start{});
  motion_.assign(bodies.size(), BodyMotion{});
  moved_ = true;
  detail::reserveGrowing(constraints_, manifolds.size());  // a constraint is large: no copies
  // Sized once, before any constraint points into it.
  std::size_t pointRoom = 0;
  for (const collision::Manifold& m : manifolds) pointRoom += m.pointCount;
  points_.resize(pointRoom);
  std::size_t pointsUsed = 0;
  const Split split{splitContact, splitStatic};
  orderByLevel(manifolds);
  for (std::size_t k = 0; k < levelOrder_.size(); ++k) {
    const std::uint32_t index = levelOrder_[k];
    if (k + kPrefetchAhead < levelOrder_.size()) {
      const std::uint32_t ahead = levelOrder_[k + kPrefetchAhead];
      prefetchOpening(&manifolds[ahead]);
      prefetchOpening(&memories[ahead]);
    }
    const collision::Manifold& m = manifolds[index];
    buildConstraint(m, memories[index], h, split, points_.data() + pointsUsed,
                    constraints_.emplace_back());
    pointsUsed += m.pointCount;
  }
  // What the constraints share: each body's reach and pose at prepare, the push list.
  for (std::size_t k = 0; k < constraints_.size(); ++k) {
    const Constraint& c = constraints_[k];
    for (std::size_t i = 0; i < c.pointCount; ++i) {
      Push& a = push_[c.slotA];
      Push& b = push_[c.slotB];
      a.reachSquared = std::max(a.reachSquared, c.points[i].leverA.squaredNorm());
      b.reachSquared = std::max(b.reachSquared, c.points[i].leverB.squaredNorm());
    }
    for (const std::uint32_t slot : {c.slotA, c.slotB}) {
      const Body& body = *bodies[slot];
      if (body.type() == BodyType::Static || starts_[slot].known) continue;
      starts_[slot] = {body.position(), body.orientation(), true};
      movingSlots_.push_back(slot);
    }
    pointCount_ += c.pointCount;
    if (mayPush(c, h * settings.substeps)) pushable_.push_back(k);
    anyRestitution_ = anyRestitution_ || c.restitution != 0.0;
  }
  switch (laneWidth()) {
    case LaneWidth::Baseline: kernels_ = baselineLaneKernels(); break;
    case LaneWidth::Sixteen: kernels_ = sixteenRegisterLaneKernels(); break;
    case LaneWidth::Widest:
    case LaneWidth::Scalar: kernels_ = laneKernels(); break;
  }
  buildLanes();
}

namespace {

// A constraint's sequential level is one more than that of the latest earlier constraint (in
// manifold order) on either of its moving bodies, so a body's constraints have rising sequential
// levels: at most kBandDepth of them fall in one band of kBandDepth sequential levels, and the
// two bodies of a constraint have at most 2 (kBandDepth - 1) others there. Of 2 kBandDepth
// levels a band holds, one is therefore always free for it.
constexpr std::uint32_t kBandDepth = 8;
constexpr std::uint32_t kLevelsPerBand = 2 * kBandDepth;
constexpr std::uint32_t kBandMask = (std::uint32_t{1} << kLevelsPerBand) - 1;
static_assert(kLevelsPerBand <= 32, "a body's levels in its band are one 32-bit mask");

}  // namespace

// Levels: groups of constraints that share no moving body, swept one after another, so that a
// level's constraints can be solved side by side in SIMD lanes (contact_lanes.h), and each pass,
// forwards or backwards, computes the same bits however its levels are swept. Within a level the
// order is free; what the levels decide is which constraint sees which one's impulses first.
//
// Sequential levels alone keep Gauss-Seidel in manifold order exactly, and leave a chain (a
// tower, one constraint a level) on one lane. So the sequential levels are taken in bands of
// kBandDepth, and a constraint with several points takes the lowest level of its band that
// neither of its bodies holds yet: a band's order is traded for full lanes (a tower of ten
// cubes red-black, two batches of four), while across bands it is kept, so that a correction
// still crosses a tall stack in a pass (coloured over the whole pile at once, the 210-cube
// pyramid drifted twice as far). A constraint of one point (a ball's, a rim's, an apex's) keeps its
// sequential place in its band where it is free: a row of balls hands an impact along itself in one
// pass only in that order, and out of it a row meeting at 2 m/s with e = 0 gave back 7e-4 J of its
// springs' energy in one step (docs/solver.md, section 2e).
void ImpulseSolver::orderByLevel(std::span<const collision::Manifold> manifolds) {
  levelOrder_.clear();
  manifoldLevel_.clear();
  nextLevel_.assign(bodies_.size(), 0);
  heldLevels_.assign(bodies_.size(), HeldLevels{});
  std::uint32_t levels = 0;
  for (std::uint32_t index = 0; index < manifolds.size(); ++index) {
    const collision::Manifold& m = manifolds[index];
    // A manifold's owners are live bodies: the world drops a body's manifolds with it.
    const std::size_t slotA = static_cast<std::size_t>(m.ownerA >> 32);
    const std::size_t slotB = static_cast<std::size_t>(m.ownerB >> 32);
    TUMBLE_ASSERT(bodies_[slotA] && bodies_[slotB]);
    TUMBLE_ASSERT(m.pointCount <= collision::kMaxManifoldPoints);
    const Body& a = *bodies_[slotA];
    const Body& b = *bodies_[slotB];
    // Sleeping islands never touch awake ones (World wakes them first), so skipping them leaves
    // nothing unsolved.
    if (!(a.isDynamic() && !a.isAsleep()) && !(b.isDynamic() && !b.isAsleep())) continue;
    // Only a dynamic body is written by a pass; static and kinematic ones are read only.
    std::size_t movingSlots[2];
    std::size_t movingCount = 0;
    if (a.isDynamic()) movingSlots[movingCount++] = slotA;
    if (b.isDynamic()) movingSlots[movingCount++] = slotB;
    const std::span<const std::size_t> moving(movingSlots, movingCount);
    std::uint32_t sequential = 0;
    for (const std::size_t slot : moving) sequential = std::max(sequential, nextLevel_[slot]);
    const std::uint32_t band = sequential / kBandDepth;
    std::uint32_t held = 0;
    for (const std::size_t slot : moving) {
      nextLevel_[slot] = sequential + 1;
      if (heldLevels_[slot].band == band) held |= heldLevels_[slot].mask;
    }
    const std::uint32_t open = ~held & kBandMask;
    TUMBLE_ASSERT(open != 0);
    const std::uint32_t from = m.pointCount == 1 ? sequential % kBandDepth : 0;
    const std::uint32_t openFrom = open >> from << from;
    const auto inBand = static_cast<std::uint32_t>(std::countr_zero(openFrom ? openFrom : open));
    for (const std::size_t slot : moving) {
      HeldLevels& h = heldLevels_[slot];
      if (h.band != band) h = {band, 0};
      h.mask |= std::uint32_t{1} << inBand;
    }
    const std::uint32_t level = band * kLevelsPerBand + inBand;
    levels = std::max(levels, level + 1);
    levelOrder_.push_back(index);
    manifoldLevel_.push_back(level);
  }
  // A counting sort, stable, so each level keeps the manifold order; levelEnd_[l] is where
  // level l ends in the sorted order.
  levelEnd_.assign(levels, 0);
  for (const std::uint32_t level : manifoldLevel_) ++levelEnd_[level];
  std::uint32_t end = 0;
  for (std::uint32_t& count : levelEnd_) count = end += count;
  sortedOrder_.resize(levelOrder_.size());
  for (std::size_t k = levelOrder_.size(); k-- > 0;)
    sortedOrder_[--levelEnd_[manifoldLevel_[k]]] = levelOrder_[k];
  // Placing from the back moved each entry to its level's start: put the ends back.
  for (std::uint32_t level = 0; level < levels; ++level)
    levelEnd_[level] = level + 1 < levels ? levelEnd_[level + 1] : end;
  levelOrder_.swap(sortedOrder_);
}

void ImpulseSolver::buildConstraint(const collision::Manifold& m, ManifoldMemory& memory, double h,
                                    const Split& split, Point* points, Constraint& c) const {
  Body* a = bodies_[static_cast<std::size_t>(m.ownerA >> 32)];
  Body* b = bodies_[static_cast<std::size_t>(m.ownerB >> 32)];
  c.memory = &memory;
  c.a = a;
  c.b = b;
  c.normal = m.normal;
  c.tangent[0] = m.tangent1;
  c.tangent[1] = m.tangent2;
  c.friction = mixFriction(a->friction(), b->friction());
  c.restitution = mixRestitution(a->restitution(), b->restitution());
  c.rollingResistance = mixRollingResistance(a->rollingResistance(), b->rollingResistance());
  c.spinningFriction = mixRollingResistance(a->spinningFriction(), b->spinningFriction());
  c.normalGravity = relativeGravity(*a, *b, settings_.gravity).dot(c.normal);
  // Read only by the rows they bound (solveRollingAndSpin).
  c.spinMass = c.spinningFriction > 0.0 ? angularEffectiveMass(*a, *b, c.normal) : 0.0;
  c.rollingMass[0] = c.rollingResistance > 0.0 ? angularEffectiveMass(*a, *b, c.tangent[0]) : 0.0;
  c.rollingMass[1] = c.rollingResistance > 0.0 ? angularEffectiveMass(*a, *b, c.tangent[1]) : 0.0;
  c.spinImpulse = 0.0;
  c.lanePoints = nullptr;
  c.lane = 0;
  c.rollingImpulse[0] = c.rollingImpulse[1] = 0.0;
  c.points = points;
  c.pointCount = m.pointCount;
  const bool betweenMovingBodies = a->isDynamic() && b->isDynamic();
  c.softness = betweenMovingBodies ? &contactSoftness_ : &staticSoftness_;
  c.splitDepth = betweenMovingBodies ? split.contact : split.immovable;
  // Against an immovable body the row already runs at twice the rate: stiffened for its load as
  // well, it made a light body carrying a heavy one rock for ever (docs/solver.md, section 2b).
  const auto springFor = [&](double mass, double impulse) {
    return betweenMovingBodies ? loadSoftness(*c.softness, mass, impulse, h) : *c.softness;
  };
  c.slotA = static_cast<std::uint32_t>(m.ownerA >> 32);
  c.slotB = static_cast<std::uint32_t>(m.ownerB >> 32);
  const bool softStep = settings_.contactSolver == ContactSolver::SoftStep;
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    const collision::ContactPoint& cp = m.points[i];
    const PointMemory& kept = memory.points[i];
    Point& p = c.points[i];
    p.leverA = a->orientation() * cp.localA;
    p.leverB = b->orientation() * cp.localB;
    p.separation = -cp.depth;
    const Vec3* directions[3] = {&c.normal, &c.tangent[0], &c.tangent[1]};
    for (std::size_t r = 0; r < 3; ++r)
      p.rows[r] = makeRow(*a, *b, p.leverA, p.leverB, *directions[r]);
    p.normalMass = rowMass(*a, *b, p.rows[0]);
    p.normalImpulse = kept.normalImpulse;
    p.softness = springFor(p.normalMass, p.normalImpulse);
    p.tangentImpulse[0] = kept.tangentImpulse[0];
    p.tangentImpulse[1] = kept.tangentImpulse[1];
    for (int t = 0; t < 2; ++t) {
      p.drift[t] = kept.drift[t];
      // Pulled back at a share of the contact's bias rate, as an overlap is pushed out.
      p.anchorSpeed[t] = softStep ? kAnchorShare * p.softness.biasRate * kept.drift[t] : 0.0;
    }
    p.frictionMass = frictionMass(*a, *b, p.rows[1], p.rows[2]);
    // Only the sequential impulse variant reads it: the soft step resolves impacts itself.
    p.approachSpeed =
        softStep
            ? 0.0
            : impactSpeed(c.normalGravity,
                          relativeVelocity(*a, *b, p.leverA, p.leverB).dot(c.normal), -cp.depth);
  }
  if (c.pointCount == 1) {
    // The mean of one point is the point (a division by one is exact), and so is its row.
    const Point& only = c.points[0];
    c.centreLeverA = only.leverA;
    c.centreLeverB = only.leverB;
    c.centreSeparation = only.separation;
    c.centreRow = only.rows[0];
    c.centreMass = only.normalMass;
    c.centreSoftness = only.softness;
    return;
  }
  c.centreLeverA.setZero();
  c.centreLeverB.setZero();
  c.centreSeparation = 0.0;
  double load = 0.0;
  for (std::size_t i = 0; i < c.pointCount; ++i) {
    c.centreLeverA += c.points[i].leverA / double(c.pointCount);
    c.centreLeverB += c.points[i].leverB / double(c.pointCount);
    c.centreSeparation += c.points[i].separation / double(c.pointCount);
    load += c.points[i].normalImpulse;
  }
  c.centreRow = makeRow(*a, *b, c.centreLeverA, c.centreLeverB, c.normal);
  c.centreMass = rowMass(*a, *b, c.centreRow);
  c.centreSoftness = springFor(c.centreMass, load);
}

void ImpulseSolver::applyImpulse(Constraint& c, const Point& p, const Vec3& impulse) {
  Body& a = *c.a;
  Body& b = *c.b;
  if (a.isDynamic()) {
    a.linearVelocity_ -= a.inverseMass() * impulse;
    a.angularVelocity_ -= a.inverseInertiaWorld() * p.leverA.cross(impulse);
  }
  if (b.isDynamic()) {
    b.linearVelocity_ += b.inverseMass() * impulse;
    b.angularVelocity_ += b.inverseInertiaWorld() * p.leverB.cross(impulse);
  }
}

double ImpulseSolver::rowVelocity(const Constraint& c, const Vec3& direction, const Row& row) {
  return direction.dot(c.b->linearVelocity() - c.a->linearVelocity()) +
         row.crossB.dot(c.b->angularVelocity()) - row.crossA.dot(c.a->angularVelocity());
}

void ImpulseSolver::applyRowImpulse(Constraint& c, const Vec3& direction, const Row& row,
                                    double impulse) {
  Body& a = *c.a;
  Body& b = *c.b;
  if (a.isDynamic()) {
    a.linearVelocity_ -= (a.inverseMass() * impulse) * direction;
    a.angularVelocity_ -= impulse * row.angularA;
  }
  if (b.isDynamic()) {
    b.linearVelocity_ += (b.inverseMass() * impulse) * direction;
    b.angularVelocity_ += impulse * row.angularB;
  }
}

void ImpulseSolver::applyAngularImpulse(Constraint& c, const Vec3& impulse) {
  if (c.a->isDynamic()) c.a->angularVelocity_ -= c.a->inverseInertiaWorld() * impulse;
  if (c.b->isDynamic()) c.b->angularVelocity_ += c.b->inverseInertiaWorld() * impulse;
}

void ImpulseSolver::solveRollingAndSpin(Constraint& c) {
  double load = 0.0;
  for (std::size_t i = 0; i < c.pointCount; ++i) load += c.points[i].normalImpulse;
  if (c.spinningFriction > 0.0) {
    const double bound = c.spinningFriction * load;
    const double spin = (c.b->angularVelocity() - c.a->angularVelocity()).dot(c.normal);
    const double accumulated = std::clamp(c.spinImpulse - c.spinMass * spin, -bound, bound);
    applyAngularImpulse(c, (accumulated - c.spinImpulse) * c.normal);
    c.spinImpulse = accumulated;
  }
  if (c.rollingResistance > 0.0) {
    // Bounded as one vector (a disc, not a square), so resistance does not depend on which way
    // the tangent basis happens to point.
    const double bound = c.rollingResistance * load;
    const Vec3 relative = c.b->angularVelocity() - c.a->angularVelocity();
    double wanted[2];
    for (int t = 0; t < 2; ++t) {
      wanted[t] = c.rollingImpulse[t] - c.rollingMass[t] * relative.dot(c.tangent[t]);
    }
    const double length = std::hypot(wanted[0], wanted[1]);
    const double scale = length > bound ? bound / length : 1.0;
    Vec3 impulse = Vec3::Zero();
    for (int t = 0; t < 2; ++t) {
      const double accumulated = scale * wanted[t];
      impulse += (accumulated - c.rollingImpulse[t]) * c.tangent[t];
      c.rollingImpulse[t] = accumulated;
    }
    applyAngularImpulse(c, impulse);
  }
}

namespace {

Vec3 smallRotation(const Quat& now, const Quat& start) {
  // 2 vec(q q0^-1) is the rotation vector to third order in the angle: ample within one step.
  Quat delta = now * start.conjugate();
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();
  return 2.0 * delta.vec();
}

}  // namespace

// Once per body rather than once per constraint that reads it: a cube in a pyramid is in
// about six. A static body's motion stays zero.
void ImpulseSolver::measureMotion() {
  for (const std::uint32_t slot : movingSlots_) {
    const Body& body = *bodies_[slot];
    motion_[slot] = {body.position() - starts_[slot].position,
                     smallRotation(body.orientation(), starts_[slot].orientation)};
  }
}

void ImpulseSolver::measureMotionIfMoved() {
  if (!moved_) return;
  measureMotion();
  moved_ = false;
}

ImpulseSolver::Motion ImpulseSolver::motionSincePrepare(const Constraint& c) const {
  const BodyMotion& a = motion_[c.slotA];
  const BodyMotion& b = motion_[c.slotB];
  return {a.shift, a.turn, b.shift, b.turn, (b.shift - a.shift).dot(c.normal)};
}

// The separation is tracked to first order in the bodies' motion since prepare, with lever arms
// fixed in world space. Rotating the body-fixed anchors instead would make a rolling sphere's
// anchor climb R (1 - cos(w t)) off the ground within a step, and its contact go slack.
double ImpulseSolver::currentSeparation(const Motion& m, const Row& normalRow,
                                        double separationAtPrepare) {
  // (turn x r) . n = turn . (r x n).
  return separationAtPrepare + m.normalShift + m.turnB.dot(normalRow.crossB) -
         m.turnA.dot(normalRow.crossA);
}

std::optional<double> ImpulseSolver::departureSpeed(const Constraint& c, double separation,
                                                    double normalVelocity, double h) const {
  // Not meeting within this substep: the contact stays speculative, and a later substep (or
  // step) resolves the impact if it comes.
  if (normalVelocity >= 0.0 || separation + normalVelocity * h > 0.0) return std::nullopt;
  // In units of v_n^2, which cannot overflow however fast the bodies are.
  const double speed = -normalVelocity;
  const double gravityShare = 2.0 * c.normalGravity * separation / speed / speed;
  const double impactShare = 1.0 - gravityShare;  // v_impact^2 / v_n^2
  if (!(impactShare > 0.0) || speed * std::sqrt(impactShare) <= settings_.restitutionThreshold) {
    return std::nullopt;
  }
  // Leaving the surface at -e v_impact, and back at `separation` along the same free flight.
  const double e = c.restitution;
  return speed * std::sqrt(std::max(e * e * impactShare + gravityShare, 0.0));
}

void ImpulseSolver::resolveImpacts(double h) {
  // Each pass resolves every impacting point as a two-body collision, and a pass that finds none
  // ends it: an impact that sets a body moving towards a neighbour it then reaches within this
  // substep is found by the next pass, which carries a Newton's cradle's momentum down the row.
  // A row of n balls needs n passes at most.
  if (!anyRestitution_) return;  // every pass would skip every constraint
  measureMotionIfMoved();
  const int maxPasses = 2 * static_cast<int>(std::min<std::size_t>(pointCount_, 64)) + 2;
  for (int pass = 0; pass < maxPasses; ++pass) {
    bool anyImpact = false;
    const std::size_t count = constraints_.size();
    for (std::size_t n = 0; n < count; ++n) {
      Constraint& c = constraints_[(pass & 1) ? count - 1 - n : n];
      if (c.restitution == 0.0) continue;
      const Motion motion = motionSincePrepare(c);
      double separation[collision::kMaxManifoldPoints];
      bool everyPointImpacts = true;
      for (std::size_t i = 0; i < c.pointCount; ++i) {
        const Point& p = c.points[i];
        separation[i] = currentSeparation(motion, p.rows[0], p.separation);
        const double vn = relativeVelocity(*c.a, *c.b, p.leverA, p.leverB).dot(c.normal);
        everyPointImpacts =
            everyPointImpacts && departureSpeed(c, separation[i], vn, h).has_value();
      }
      if (c.pointCount > 1 && everyPointImpacts) {
        // A face landing flat meets the floor at all its points at once: one impulse at their
        // centroid bounces it without the spin that resolving one corner first would give it.
        double meanSeparation = 0.0;
        for (std::size_t i = 0; i < c.pointCount; ++i)
          meanSeparation += separation[i] / double(c.pointCount);
        const double vn =
            relativeVelocity(*c.a, *c.b, c.centreLeverA, c.centreLeverB).dot(c.normal);
        if (const std::optional<double> departure = departureSpeed(c, meanSeparation, vn, h)) {
          // The masses of now: applyImpulse turns the bodies with their current inertia, and
          // only the matching mass makes the bounce exact and never add energy.
          const double mass = effectiveMass(*c.a, *c.b, c.centreLeverA, c.centreLeverB, c.normal);
          const double share = (*departure - vn) * mass / double(c.pointCount);
          for (std::size_t i = 0; i < c.pointCount; ++i)
            applyImpulse(c, c.points[i], share * c.normal);
          anyImpact = true;
        }
      }
      for (std::size_t i = 0; i < c.pointCount; ++i) {
        const Point& p = c.points[i];
        const double vn = relativeVelocity(*c.a, *c.b, p.leverA, p.leverB).dot(c.normal);
        const std::optional<double> departure = departureSpeed(c, separation[i], vn, h);
        if (!departure) continue;
        const double mass = effectiveMass(*c.a, *c.b, p.leverA, p.leverB, c.normal);
        applyImpulse(c, p, ((*departure - vn) * mass) * c.normal);
        anyImpact = true;
      }
    }
    if (!anyImpact) break;
  }
}

void ImpulseSolver::warmStart() {
  // In the passes' order: within a level the order is free, so this is the manifold order's
  // answer too.
  if (!sweep_.empty()) {
    for (const SweepItem item : sweep_) {
      if (item.isBatch) {
        const LaneBatch& batch = batches_[item.index];
        kernels_.warmStart(batch, lanePoints_.data() + batch.firstPoint);
      } else {
        warmStartConstraint(constraints_[item.index]);
      }
    }
    return;
  }
  for (Constraint& c : constraints_) warmStartConstraint(c);
}

void ImpulseSolver::warmStartConstraint(Constraint& c) {
  // The angular rows start each step from zero (they are not stored in the memories) and are
  // carried from substep to substep within it; without resistance they stay zero, and applying
  // nothing is skipped.
  if (c.spinImpulse != 0.0 || c.rollingImpulse[0] != 0.0 || c.rollingImpulse[1] != 0.0) {
    applyAngularImpulse(c, c.spinImpulse * c.normal + c.rollingImpulse[0] * c.tangent[0] +
                               c.rollingImpulse[1] * c.tangent[1]);
  }
  Body& a = *c.a;
  Body& b = *c.b;
  for (std::size_t i = 0; i < c.pointCount; ++i) {
    // Through the rows' angular parts, fixed at prepare, which spares turning the impulse's
    // moment through the inverse inertia.
    const Point& p = c.points[i];
    const Accumulated sum = accumulated(c, i);
    const double j[3] = {sum.normal, sum.tangent0, sum.tangent1};
    const Vec3 impulse = j[0] * c.normal + j[1] * c.tangent[0] + j[2] * c.tangent[1];
    if (a.isDynamic()) {
      a.linearVelocity_ -= a.inverseMass() * impulse;
      a.angularVelocity_ -=
          j[0] * p.rows[0].angularA + j[1] * p.rows[1].angularA + j[2] * p.rows[2].angularA;
    }
    if (b.isDynamic()) {
      b.linearVelocity_ += b.inverseMass() * impulse;
      b.angularVelocity_ +=
          j[0] * p.rows[0].angularB + j[1] * p.rows[1].angularB + j[2] * p.rows[2].angularB;
    }
  }
}

void ImpulseSolver::solve(double h, bool useBias) {
  const bool soft = settings_.contactSolver == tumble::ContactSolver::SoftStep;
  const double inverseH = 1.0 / h;
  ++pass_;
  measureMotionIfMoved();
  // The orders depend on the pass's place in its step only, so that every step of a resting pile
  // is solved alike and can reach a fixed point. Orders that moved on from step to step kept it
  // cycling between their four slightly different answers, micrometres and millijoules apart, for
  // ever. Within a step the biased passes (odd) and the relaxing ones (even) each go through all
  // four combinations of point and constraint order.
  const std::uint64_t passInStep = pass_ - passAtPrepare_;
  const bool backwardsPoints = ((passInStep >> 1) ^ passInStep) & 1;
  const bool backwardsConstraints = (passInStep >> 2) & 1;
  // Sweeping the constraints forwards and backwards in turn (symmetric Gauss-Seidel) spreads a
  // correction through a stack in both directions instead of favouring the first pair.
  if (soft && !sweep_.empty()) {
    const LanePass lanePass{inverseH, settings_.maxPushVelocity, useBias, backwardsPoints};
    const std::size_t count = sweep_.size();
    for (std::size_t n = 0; n < count; ++n) {
      const SweepItem item = sweep_[backwardsConstraints ? count - 1 - n : n];
      if (item.isBatch) solveBatch(batches_[item.index], lanePass);
      else solveConstraint(constraints_[item.index], inverseH, useBias, backwardsPoints);
    }
    return;
  }
  const std::size_t count = constraints_.size();
  for (std::size_t n = 0; n < count; ++n) {
    solveConstraint(constraints_[backwardsConstraints ? count - 1 - n : n], inverseH, useBias,
                    backwardsPoints);
  }
}

void ImpulseSolver::solveConstraint(Constraint& c, double inverseH, bool useBias,
                                    bool backwardsPoints) {
  const bool soft = settings_.contactSolver == tumble::ContactSolver::SoftStep;
  const Motion motion = motionSincePrepare(c);
  if (c.pointCount > 1) solveCentre(c, motion, inverseH, useBias);
  for (std::size_t k = 0; k < c.pointCount; ++k) {
    // Alternating the order from pass to pass keeps Gauss-Seidel from favouring one corner,
    // which would slowly twist and walk a stack sideways.
    const std::size_t i = backwardsPoints ? c.pointCount - 1 - k : k;
    Point& p = c.points[i];
    const double separation = currentSeparation(motion, p.rows[0], p.separation);
    auto [bias, massScale, impulseScale] =
        normalTarget(c, p.softness, separation, inverseH, useBias);
    if (!soft && p.approachSpeed < -settings_.restitutionThreshold && c.restitution > 0.0) {
      // The classic solver folds restitution into the velocity target.
      bias = std::min(bias, c.restitution * p.approachSpeed);
    }
    const double vn = rowVelocity(c, c.normal, p.rows[0]);
    double impulse = -p.normalMass * massScale * (vn + bias) - impulseScale * p.normalImpulse;
    const double accumulated = std::max(p.normalImpulse + impulse, 0.0);
    impulse = accumulated - p.normalImpulse;
    p.normalImpulse = accumulated;
    applyRowImpulse(c, c.normal, p.rows[0], impulse);
  }
  // Friction after the normal rows, so that its bound uses this pass's normal impulses.
  for (std::size_t i = 0; i < c.pointCount; ++i) solveFriction(c, c.points[i], soft && useBias);
  solveRollingAndSpin(c);
}

namespace {

// The lanes read a body's two 3-vectors as six doubles from the first: Body's velocities and
// BodyMotion's shift and turn are declared one after the other for that.
double* sixDoubles(Vec3& first, Vec3& second) {
  TUMBLE_ASSERT(second.data() == first.data() + 3);
  return first.data();
}

void setLane(LaneVec& to, std::size_t lane, const Vec3& value) {
  to.x.lane[lane] = value.x();
  to.y.lane[lane] = value.y();
  to.z.lane[lane] = value.z();
}
void setLane(LaneRow& to, std::size_t lane, const ImpulseSolver::Row& row) {
  setLane(to.crossA, lane, row.crossA);
  setLane(to.crossB, lane, row.crossB);
  setLane(to.angularA, lane, row.angularA);
  setLane(to.angularB, lane, row.angularB);
}

}  // namespace

// The constraints of each level that the lanes can take (no rolling resistance, no spinning
// friction) go in batches of kLanes with the same point count; the rest, and a batch that would
// have one lane, are swept one by one. Within a level the order is free: none of its constraints
// shares a moving body with another.
void ImpulseSolver::buildLanes() {
  sweep_.clear();
  batchesUsed_ = 0;
  lanePointsUsed_ = 0;
  // A batch has two lanes or more, so there is at most a batch per two constraints and a batch
  // point per two points. Both are kept from step to step and only grown (by doubling, so that a
  // pile being poured does not reallocate them at every step): addBatch writes every lane of
  // what it takes, so zeroing them first, as building them from empty did, wrote each twice (a
  // quarter of a megabyte a step in the 55-cube pyramid, a megabyte of batches and another of
  // batch points in the 1,000-sphere pile).
  const std::size_t batchRoom = (constraints_.size() + 1) / 2;
  const std::size_t pointRoom = (points_.size() + 1) / 2;
  if (batches_.size() < batchRoom) {
    detail::reserveGrowing(batches_, batchRoom);
    batches_.resize(batchRoom);
  }
  if (lanePoints_.size() < pointRoom) {
    detail::reserveGrowing(lanePoints_, pointRoom);
    lanePoints_.resize(pointRoom);
  }
  if (settings_.contactSolver != ContactSolver::SoftStep || laneWidth() == LaneWidth::Scalar)
    return;
  std::uint32_t begin = 0;
  for (const std::uint32_t end : levelEnd_) {
    std::uint32_t pending[collision::kMaxManifoldPoints + 1][kLanes];
    std::uint32_t pendingCount[collision::kMaxManifoldPoints + 1] = {};
    const auto flush = [&](std::size_t points) {
      if (pendingCount[points] == 1) {
        sweep_.push_back({pending[points][0], false});
      } else if (pendingCount[points] > 1) {
        addBatch(std::span(pending[points], pendingCount[points]));
      }
      pendingCount[points] = 0;
    };
    for (std::uint32_t index = begin; index < end; ++index) {
      const Constraint& c = constraints_[index];
      if (c.rollingResistance > 0.0 || c.spinningFriction > 0.0 || c.pointCount == 0) {
        sweep_.push_back({index, false});
        continue;
      }
      pending[c.pointCount][pendingCount[c.pointCount]++] = index;
      if (pendingCount[c.pointCount] == kLanes) flush(c.pointCount);
    }
    for (std::size_t points = 1; points <= collision::kMaxManifoldPoints; ++points) flush(points);
    begin = end;
  }
  // Without a batch the plain sweep does the same work without the indirection.
  if (batchesUsed_ == 0) sweep_.clear();
  countLaneBatches(batchesUsed_);
}

void ImpulseSolver::addBatch(std::span<const std::uint32_t> members) {
  static_assert(collision::kMaxManifoldPoints <= kMaxLanePoints);
  sweep_.push_back({static_cast<std::uint32_t>(batchesUsed_), true});
  TUMBLE_ASSERT(members.size() >= 2 && batchesUsed_ < batches_.size());
  LaneBatch& batch = batches_[batchesUsed_++];
  batch.lanes = static_cast<std::uint32_t>(members.size());
  batch.pointCount = static_cast<std::uint32_t>(constraints_[members[0]].pointCount);
  batch.firstPoint = static_cast<std::uint32_t>(lanePointsUsed_);
  lanePointsUsed_ += batch.pointCount;
  TUMBLE_ASSERT(lanePointsUsed_ <= lanePoints_.size());
  LanePoint* points = lanePoints_.data() + batch.firstPoint;
  const auto setPointLane = [](LanePoint& to, std::size_t lane, const Point& p) {
    for (std::size_t r = 0; r < 3; ++r) setLane(to.rows[r], lane, p.rows[r]);
    to.separation.lane[lane] = p.separation;
    to.normalMass.lane[lane] = p.normalMass;
    to.frictionMass.lane[lane] = p.frictionMass;
    to.biasRate.lane[lane] = p.softness.biasRate;
    to.massScale.lane[lane] = p.softness.massScale;
    to.impulseScale.lane[lane] = p.softness.impulseScale;
    to.anchorSpeed0.lane[lane] = p.anchorSpeed[0];
    to.anchorSpeed1.lane[lane] = p.anchorSpeed[1];
    to.normalImpulse.lane[lane] = p.normalImpulse;
    to.tangentImpulse0.lane[lane] = p.tangentImpulse[0];
    to.tangentImpulse1.lane[lane] = p.tangentImpulse[1];
  };
  // A lane out of use reads zeros and writes nothing: its bodies are a zero state, and its
  // points, which may hold an earlier step's, are cleared.
  static const double idle[6] = {};
  static const Point idlePoint = [] {
    Point p;
    p.softness = {0.0, 0.0, 0.0};
    return p;
  }();
  for (std::size_t lane = 0; lane < kLanes; ++lane) {
    batch.velocityA[lane] = batch.velocityB[lane] = const_cast<double*>(idle);
    batch.motionA[lane] = batch.motionB[lane] = idle;
  }
  for (std::size_t lane = members.size(); lane < kLanes; ++lane) {
    for (LaneVec* v :
         {&batch.normal, &batch.tangent0, &batch.tangent1, &batch.centreRow.crossA,
          &batch.centreRow.crossB, &batch.centreRow.angularA, &batch.centreRow.angularB}) {
      setLane(*v, lane, Vec3::Zero());
    }
    for (LaneScalar* v :
         {&batch.friction, &batch.splitDepth, &batch.inverseMassA, &batch.inverseMassB,
          &batch.dynamicA, &batch.dynamicB, &batch.centreSeparation, &batch.centreMass,
          &batch.centreBiasRate, &batch.centreMassScale, &batch.centreImpulseScale}) {
      v->lane[lane] = 0.0;
    }
    for (std::size_t i = 0; i < batch.pointCount; ++i) setPointLane(points[i], lane, idlePoint);
  }
  for (std::size_t lane = 0; lane < members.size(); ++lane) {
    Constraint& c = constraints_[members[lane]];
    c.lanePoints = points;
    c.lane = static_cast<std::uint32_t>(lane);
    batch.velocityA[lane] = sixDoubles(c.a->linearVelocity_, c.a->angularVelocity_);
    batch.velocityB[lane] = sixDoubles(c.b->linearVelocity_, c.b->angularVelocity_);
    batch.motionA[lane] = sixDoubles(motion_[c.slotA].shift, motion_[c.slotA].turn);
    batch.motionB[lane] = sixDoubles(motion_[c.slotB].shift, motion_[c.slotB].turn);
    setLane(batch.normal, lane, c.normal);
    setLane(batch.tangent0, lane, c.tangent[0]);
    setLane(batch.tangent1, lane, c.tangent[1]);
    setLane(batch.centreRow, lane, c.centreRow);
    batch.friction.lane[lane] = c.friction;
    batch.splitDepth.lane[lane] = c.splitDepth;
    batch.inverseMassA.lane[lane] = c.a->inverseMass();
    batch.inverseMassB.lane[lane] = c.b->inverseMass();
    batch.dynamicA.lane[lane] = c.a->isDynamic() ? 1.0 : 0.0;
    batch.dynamicB.lane[lane] = c.b->isDynamic() ? 1.0 : 0.0;
    batch.centreSeparation.lane[lane] = c.centreSeparation;
    batch.centreMass.lane[lane] = c.centreMass;
    batch.centreBiasRate.lane[lane] = c.centreSoftness.biasRate;
    batch.centreMassScale.lane[lane] = c.centreSoftness.massScale;
    batch.centreImpulseScale.lane[lane] = c.centreSoftness.impulseScale;
    for (std::size_t i = 0; i < c.pointCount; ++i) setPointLane(points[i], lane, c.points[i]);
  }
}

void ImpulseSolver::solveBatch(const LaneBatch& batch, const LanePass& pass) {
  kernels_.solve(batch, lanePoints_.data() + batch.firstPoint, pass);
}

ImpulseSolver::Accumulated ImpulseSolver::accumulated(const Constraint& c, std::size_t i) {
  if (c.lanePoints) {
    const LanePoint& p = c.lanePoints[i];
    return {p.normalImpulse.lane[c.lane], p.tangentImpulse0.lane[c.lane],
            p.tangentImpulse1.lane[c.lane]};
  }
  const Point& p = c.points[i];
  return {p.normalImpulse, p.tangentImpulse[0], p.tangentImpulse[1]};
}

double ImpulseSolver::currentDrift(const Constraint& c, const Point& p, const Motion& m, int t) {
  const Row& row = p.rows[1 + t];
  return p.drift[t] + c.tangent[t].dot(m.shiftB - m.shiftA) + m.turnB.dot(row.crossB) -
         m.turnA.dot(row.crossA);
}

void ImpulseSolver::solveFriction(Constraint& c, Point& p, bool anchored) {
  // Coulomb's cone: the tangent impulse is one vector in the contact plane, bounded by the disc
  // |J_t| <= mu J_n. Clamping each tangent on its own would bound it by a square instead, and a
  // slide along the square's diagonal would feel sqrt(2) mu N. Both rows read the velocity
  // before either is applied, and share one mass (frictionMass), so the increment points against
  // the slip; while sliding, the accumulated impulse already points that way, and the clamped
  // vector is then exactly mu J_n against the slip, as Coulomb's law has it.
  const double bound = c.friction * p.normalImpulse;
  Body& a = *c.a;
  Body& b = *c.b;
  const Vec3 linear = b.linearVelocity() - a.linearVelocity();
  const Row& first = p.rows[1];
  const Row& second = p.rows[2];
  const double slip[2] = {c.tangent[0].dot(linear) + first.crossB.dot(b.angularVelocity()) -
                              first.crossA.dot(a.angularVelocity()),
                          c.tangent[1].dot(linear) + second.crossB.dot(b.angularVelocity()) -
                              second.crossA.dot(a.angularVelocity())};
  // Anchored, a sticking point is also pulled back to where it first held: velocity rows alone
  // hold it only as far as one pass converges, and what they miss adds up into creep
  // (docs/solver.md, section 2d).
  const double speed[2] = {anchored ? slip[0] + p.anchorSpeed[0] : slip[0],
                           anchored ? slip[1] + p.anchorSpeed[1] : slip[1]};
  const double wanted[2] = {p.tangentImpulse[0] - p.frictionMass * speed[0],
                            p.tangentImpulse[1] - p.frictionMass * speed[1]};
  // Squared, so that a sticking point (the common case) needs no square root; nor does a point
  // that carries no load, whose bound is zero and whose friction is then released whatever the
  // slip. Those are common: a fifth of a pyramid's points are speculative ones between the side
  // faces of neighbouring cubes.
  const double lengthSq = wanted[0] * wanted[0] + wanted[1] * wanted[1];
  const double scale = !(lengthSq > bound * bound) ? 1.0
                       : bound > 0.0               ? bound / std::sqrt(lengthSq)
                                                   : 0.0;
  const double delta[2] = {scale * wanted[0] - p.tangentImpulse[0],
                           scale * wanted[1] - p.tangentImpulse[1]};
  p.tangentImpulse[0] += delta[0];
  p.tangentImpulse[1] += delta[1];
  // Both rows at once: one read and one write of each body's velocities.
  const Vec3 impulse = delta[0] * c.tangent[0] + delta[1] * c.tangent[1];
  if (a.isDynamic()) {
    a.linearVelocity_ -= a.inverseMass() * impulse;
    a.angularVelocity_ -= delta[0] * first.angularA + delta[1] * second.angularA;
  }
  if (b.isDynamic()) {
    b.linearVelocity_ += b.inverseMass() * impulse;
    b.angularVelocity_ += delta[0] * first.angularB + delta[1] * second.angularB;
  }
}

ImpulseSolver::NormalTarget ImpulseSolver::normalTarget(const Constraint& c,
                                                        const Softness& softness, double separation,
                                                        double inverseH, bool useBias) const {
  if (separation > 0.0) {
    // Speculative: the bodies may close the gap this substep, but not more.
    return {separation * inverseH, 1.0, 0.0};
  }
  // A deep overlap is the split impulse's (solvePush): here it is only kept from closing.
  if (!useBias || -separation > c.splitDepth) return {0.0, 1.0, 0.0};
  return pushTarget(softness, separation, inverseH);
}

ImpulseSolver::NormalTarget ImpulseSolver::pushTarget(const Softness& soft, double separation,
                                                      double inverseH) const {
  if (settings_.contactSolver == tumble::ContactSolver::SoftStep) {
    return {std::max(soft.biasRate * separation, -settings_.maxPushVelocity), soft.massScale,
            soft.impulseScale};
  }
  const double bias =
      -settings_.baumgarte * inverseH * std::max(-separation - settings_.linearSlop, 0.0);
  return {std::max(bias, -settings_.maxPushVelocity), 1.0, 0.0};
}

// Every contact's push is bounded by maxPushVelocity, but through a pile of overlapping bodies
// the pushes add up, and in the real velocities they stay (the relax pass does not converge in a
// dense pile): ten coincident boxes left at 7.5 m/s, a hundred at 65. Overlaps deeper than the
// split depth are therefore pushed out by a split impulse: a push velocity per body that moves
// positions for one substep and is then dropped, and that is bounded per body, whatever the
// number of overlaps. Shallower overlaps, resting contact among them, keep the velocity rows'
// push, which is at most kShallowPushShare maxPushVelocity per contact there: the split depth is
// where the target reaches it. A soft contact resting under load is compressed W / (m omega^2),
// millimetres (docs/solver.md), well within it.
double ImpulseSolver::splitDepth(const Softness& softness, double h) const {
  const double shallowPush = kShallowPushShare * settings_.maxPushVelocity;
  if (settings_.contactSolver == tumble::ContactSolver::SoftStep) {
    return softness.biasRate > 0.0 ? shallowPush / softness.biasRate
                                   : std::numeric_limits<double>::infinity();
  }
  return settings_.baumgarte > 0.0 ? settings_.linearSlop + shallowPush * h / settings_.baumgarte
                                   : std::numeric_limits<double>::infinity();
}

double ImpulseSolver::pushRowVelocity(const Constraint& c, const Vec3& direction,
                                      const Row& row) const {
  const Push& a = push_[c.slotA];
  const Push& b = push_[c.slotB];
  return direction.dot(b.linear - a.linear) + row.crossB.dot(b.angular) - row.crossA.dot(a.angular);
}

void ImpulseSolver::applyPushImpulse(const Constraint& c, const Vec3& direction, const Row& row,
                                     double impulse) {
  if (c.a->isDynamic()) {
    Push& a = push_[c.slotA];
    a.linear -= (c.a->inverseMass() * impulse) * direction;
    a.angular -= impulse * row.angularA;
  }
  if (c.b->isDynamic()) {
    Push& b = push_[c.slotB];
    b.linear += (c.b->inverseMass() * impulse) * direction;
    b.angular += impulse * row.angularB;
  }
}

bool ImpulseSolver::mayPush(const Constraint& c, double dt) {
  double deepest = 0.0;
  for (std::size_t i = 0; i < c.pointCount; ++i)
    deepest = std::max(deepest, -c.points[i].separation);
  // The fastest any point of the pair can close the contact this step, from the velocities of
  // now and the relative gravity; an impact later in the step can beat it, and then the velocity
  // rows hold the overlap until the next step's push takes it.
  double reachA = 0.0, reachB = 0.0;  // squared until the last: the root of the largest square
  for (std::size_t i = 0; i < c.pointCount; ++i) {
    reachA = std::max(reachA, c.points[i].leverA.squaredNorm());
    reachB = std::max(reachB, c.points[i].leverB.squaredNorm());
  }
  reachA = std::sqrt(reachA);
  reachB = std::sqrt(reachB);
  const double closing = (c.b->linearVelocity() - c.a->linearVelocity()).norm() +
                         c.a->angularVelocity().norm() * reachA +
                         c.b->angularVelocity().norm() * reachB + std::abs(c.normalGravity) * dt;
  return deepest + closing * dt > c.splitDepth;
}

void ImpulseSolver::solvePush(double h, bool firstPass) {
  const double inverseH = 1.0 / h;
  if (firstPass) {
    for (Push& p : push_) p.linear = p.angular = Vec3::Zero();
    for (const std::size_t index : pushable_) {
      Constraint& c = constraints_[index];
      for (std::size_t i = 0; i < c.pointCount; ++i) c.points[i].pushImpulse = 0.0;
    }
    anyDeep_ = false;
  }
  // The same orders as the velocity pass just made, which has already moved the counter on.
  const std::size_t count = pushable_.size();
  if (count > 0) measureMotionIfMoved();
  for (std::size_t n = 0; n < count; ++n) {
    Constraint& c = constraints_[pushable_[(pass_ & 2) ? count - 1 - n : n]];
    const Motion motion = motionSincePrepare(c);
    for (std::size_t k = 0; k < c.pointCount; ++k) {
      const std::size_t i = (pass_ & 1) ? c.pointCount - 1 - k : k;
      Point& p = c.points[i];
      const double separation = currentSeparation(motion, p.rows[0], p.separation);
      if (-separation <= c.splitDepth) continue;
      anyDeep_ = true;
      // The velocity rows hold the real velocities off closing, so the push is a position
      // correction only: no leak of the accumulated impulse, which lives one substep.
      const NormalTarget target = pushTarget(*c.softness, separation, inverseH);
      const double vn = pushRowVelocity(c, c.normal, p.rows[0]);
      const double accumulated =
          std::max(p.pushImpulse - p.normalMass * target.massScale * (vn + target.bias), 0.0);
      applyPushImpulse(c, c.normal, p.rows[0], accumulated - p.pushImpulse);
      p.pushImpulse = accumulated;
    }
  }
}

void ImpulseSolver::applyPush(double h) {
  moved_ = true;  // the world has just integrated the positions
  if (!anyDeep_) return;
  const double limit = settings_.maxPushVelocity;
  for (std::size_t slot = 0; slot < push_.size(); ++slot) {
    Push& push = push_[slot];
    if (push.linear.isZero(0.0) && push.angular.isZero(0.0)) continue;
    // Each body's own bound, after the sweeps: the sum of many contacts' pushes cannot pass it.
    const double speed = push.linear.norm();
    if (speed > limit) push.linear *= limit / speed;
    const double surfaceSpeed = push.angular.norm() * std::sqrt(push.reachSquared);
    if (surfaceSpeed > limit) push.angular *= limit / surfaceSpeed;
    Body& body = *bodies_[slot];
    body.position_ += h * push.linear;
    if (!push.angular.isZero(0.0)) {
      body.orientation_ =
          integrateOrientation(body.orientation_, push.angular, h, settings_.rotationUpdate);
      body.refreshWorldInertia();
    }
  }
}

void ImpulseSolver::solveCentre(Constraint& c, const Motion& motion, double inverseH,
                                bool useBias) {
  // The whole manifold as one row at the centroid of its points: it carries the bulk of a load
  // (a stack's weight) symmetrically in one go, leaving the per-point rows only the balance.
  const double separation = currentSeparation(motion, c.centreRow, c.centreSeparation);
  double accumulated = 0.0;
  for (std::size_t i = 0; i < c.pointCount; ++i) accumulated += c.points[i].normalImpulse;
  const auto [bias, massScale, impulseScale] =
      normalTarget(c, c.centreSoftness, separation, inverseH, useBias);
  const double vn = rowVelocity(c, c.normal, c.centreRow);
  const double impulse = -c.centreMass * massScale * (vn + bias) - impulseScale * accumulated;
  // Shared equally, the push may not make any point pull.
  const double share = impulse / double(c.pointCount);
  for (std::size_t i = 0; i < c.pointCount; ++i) {
    if (c.points[i].normalImpulse + share < 0.0) return;
  }
  for (std::size_t i = 0; i < c.pointCount; ++i) c.points[i].normalImpulse += share;
  applyRowImpulse(c, c.normal, c.centreRow, impulse);
}

void ImpulseSolver::storeImpulses() {
  static const Motion kNoMotion{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.0};
  const bool anchored = settings_.contactSolver == ContactSolver::SoftStep;
  if (anchored) measureMotionIfMoved();
  for (Constraint& c : constraints_) {
    // The drift is the soft step's alone, and only it measures the motion for it.
    const Motion motion = anchored ? motionSincePrepare(c) : kNoMotion;
    for (std::size_t i = 0; i < c.pointCount; ++i) {
      PointMemory& cp = c.memory->points[i];
      const Accumulated sum = accumulated(c, i);
      cp.normalImpulse = sum.normal;
      cp.tangentImpulse[0] = sum.tangent0;
      cp.tangentImpulse[1] = sum.tangent1;
      // A point whose friction reached its bound slides, and its anchor goes with it.
      const double bound = c.friction * sum.normal;
      const bool holds = sum.tangent0 * sum.tangent0 + sum.tangent1 * sum.tangent1 <
                         kHeldShare * kHeldShare * bound * bound;
      for (int t = 0; t < 2; ++t)
        cp.drift[t] = anchored && holds ? currentDrift(c, c.points[i], motion, t) : 0.0;
    }
  }
}

}  // namespace tumble::detail
