// Integration: the angular integrators as pure functions of one body's state
// (tumble/integrators.h; derivations in docs/theory.md), and the world's loops that apply them to
// its bodies, every substep for bodies in contact and once per step for the rest.

#include <algorithm>
#include <array>
#include <cmath>

#include "tumble/integrators.h"
#include "tumble/world.h"

namespace tumble {
namespace {

// Below this half angle (rad) the sines and cosines of a turn come from their Taylor series to
// the fifth and fourth power: the first omitted terms, x^7 / 5040 and x^6 / 720, are under 1e-19
// relative to them at the whole angle, far below a double's rounding, while a resting body
// (turning by micro-radians a substep) no longer pays for libm.
constexpr double kShortSeriesHalfAngle = 1e-3;
// Below this one, to the seventh and sixth power: the omitted x^9 / 9! and x^8 / 8! are under
// 1e-18 relative at the whole angle. A quarter of a spinning box's turns fall between the two.
constexpr double kLongSeriesHalfAngle = 1e-2;

struct SineCosine {
  double sine, cosine;
};

// The correction is at most 7e-7 of the leading term, so the one rounding that matters is the
// last subtraction's: over two million random angles from 1e-15 to 2e-3 the sine differed from
// libm's in one and the cosine in eight, each by one unit in the last place; the long series, from
// 1e-3 to 2e-2, in 43 and 489, by one unit too. The rounded 1/120 and 1/24 stand in for
// divisions, whose latency a free body's 31 turns a step, each waiting on the last, paid in full.
inline SineCosine shortSeries(double x) {
  const double x2 = x * x;
  return {x - x * x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0)), 1.0 - x2 * (0.5 - x2 * (1.0 / 24.0))};
}

inline SineCosine longSeries(double x) {
  const double x2 = x * x;
  return {x - x * x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 * (1.0 / 5040.0))),
          1.0 - x2 * (0.5 - x2 * (1.0 / 24.0 - x2 * (1.0 / 720.0)))};
}

// sin and cos of `x`, from the series where they are exact to rounding.
inline SineCosine sineCosine(double x) {
  if (std::abs(x) < kShortSeriesHalfAngle) return shortSeries(x);
  if (std::abs(x) < kLongSeriesHalfAngle) return longSeries(x);
  return {std::sin(x), std::cos(x)};
}

}  // namespace

Quat integrateOrientation(const Quat& orientation, const Vec3& omega, double h,
                          RotationUpdate update) {
  if (update == RotationUpdate::Tutorial) {
    const Quat omegaQuat(0.0, 0.5 * h * omega.x(), 0.5 * h * omega.y(), 0.5 * h * omega.z());
    Quat next = orientation;
    next.coeffs() += (omegaQuat * orientation).coeffs();
    return next.normalized();
  }
  const double angle = omega.norm() * h;
  if (angle == 0.0) {
    return orientation;
  }
  // A resting body turns by micro-radians a substep: the half angle's sine and cosine come from
  // the series, as Eigen::AngleAxisd would take them from libm.
  const SineCosine half = sineCosine(0.5 * angle);
  const Vec3 axis = half.sine * (omega / omega.norm());
  const Quat turn(half.cosine, axis.x(), axis.y(), axis.z());
  // Renormalising costs little and stops round-off from accumulating over millions of steps.
  return (turn * orientation).normalized();
}

double dampingFactor(DampingModel model, double c, double dt) {
  if (c == 0.0) {
    return 1.0;
  }
  if (model == DampingModel::PerFrame) {
    // The chapter's factor goes negative past dt = 1/c; clamp so damping never reverses motion.
    return std::max(0.0, 1.0 - c * dt);
  }
  return std::exp(-c * dt);
}

Vec3 implicitGyroscopicStep(const Quat& orientation, const Vec3& principalInertia,
                            const Vec3& omega, double h) {
  // Body space keeps the inertia constant, so the residual and its Jacobian are cheap:
  //   f(w) = I (w - w0) + h w x (I w),   J = I + h (skew(w) I - skew(I w)).
  // Starting the Newton iteration at w0 makes the first residual h w0 x (I w0).
  const Vec3 w0 = orientation.conjugate() * omega;
  const Mat3 inertia = principalInertia.asDiagonal();
  const Vec3 angularMomentum = principalInertia.cwiseProduct(w0);
  const Vec3 residual = h * w0.cross(angularMomentum);
  const Mat3 jacobian = inertia + h * (skew(w0) * inertia - skew(angularMomentum));
  const Vec3 w1 = w0 - jacobian.partialPivLu().solve(residual);
  return orientation * w1;
}

namespace {

// A turn's sines and cosines: of its angle, for the momentum, and of its half, for the quaternion.
// The momentum's turn waits on the last turn's momentum while the quaternion's waits on nothing,
// so the angle's own series (a shorter chain than doubling the half angle's) runs beside the half
// angle's.
struct TurnTrig {
  SineCosine whole, half;
};

inline TurnTrig turnTrig(double angle) {
  const double half = 0.5 * angle;
  if (std::abs(half) < kShortSeriesHalfAngle) return {shortSeries(angle), shortSeries(half)};
  if (std::abs(half) < kLongSeriesHalfAngle) return {longSeries(angle), longSeries(half)};
  const SineCosine h = sineCosine(half);
  return {{2.0 * h.sine * h.cosine, 1.0 - 2.0 * h.sine * h.sine}, h};
}

// The exact flow of c L_i^2 / 2 for `axisRate` c: the body turns about its axis i at c L_i.
// Quaternion (x, y, z, w) and momentum are updated in place. The axis is a template argument so
// that a chain of turns keeps both in registers: read through memory with a run-time index, each
// turn waited on a store of the last.
template <int Axis>
[[gnu::always_inline]] inline void turnAbout(double* q, double* momentum, double axisRate,
                                             double t) {
  constexpr int j = (Axis + 1) % 3;
  constexpr int k = (Axis + 2) % 3;
  const TurnTrig r = turnTrig(t * axisRate * momentum[Axis]);
  const double lj = momentum[j];
  const double lk = momentum[k];
  momentum[j] = r.whole.cosine * lj + r.whole.sine * lk;
  momentum[k] = -r.whole.sine * lj + r.whole.cosine * lk;
  // q * [hc, hs e_axis], written out: the axis quaternion has one non-zero component.
  const double hs = r.half.sine, hc = r.half.cosine;
  const double w = q[3], qa = q[Axis], qj = q[j], qk = q[k];
  q[3] = hc * w - hs * qa;
  q[Axis] = hc * qa + hs * w;
  q[j] = hc * qj + hs * qk;
  q[k] = hc * qk - hs * qj;
}

// One symmetric splitting step A(h/2) B(h/2) C(h) B(h/2) A(h/2) of the flows H_i = L_i^2 / (2 I_i):
// each the exact turn of the body about its axis i at L_i / I_i, with the body-frame momentum
// turned the opposite way, so world L is untouched. The axes are template arguments, so that the
// five turns keep quaternion and momentum in registers.
template <int A, int B, int C>
void strangStep(double* q, double* momentum, const Vec3& principalInertia, double h) {
  turnAbout<A>(q, momentum, 1.0 / principalInertia[A], 0.5 * h);
  turnAbout<B>(q, momentum, 1.0 / principalInertia[B], 0.5 * h);
  turnAbout<C>(q, momentum, 1.0 / principalInertia[C], h);
  turnAbout<B>(q, momentum, 1.0 / principalInertia[B], 0.5 * h);
  turnAbout<A>(q, momentum, 1.0 / principalInertia[A], 0.5 * h);
}

// The steps of `weights` (each times h), with the axis order dispatched once for all of them.
template <std::size_t N>
void strangSteps(Quat& orientation, Vec3& bodyMomentum, const Vec3& principalInertia, double h,
                 const SplittingAxes& axes, const std::array<double, N>& weights) {
  double q[4], momentum[3];
  std::copy_n(orientation.coeffs().data(), 4, q);
  std::copy_n(bodyMomentum.data(), 3, momentum);
  const auto run = [&]<int A, int B, int C>() {
    for (const double weight : weights)
      strangStep<A, B, C>(q, momentum, principalInertia, weight * h);
  };
  switch (9 * axes[0] + 3 * axes[1] + axes[2]) {
    case 5: run.template operator()<0, 1, 2>(); break;
    case 7: run.template operator()<0, 2, 1>(); break;
    case 11: run.template operator()<1, 0, 2>(); break;
    case 15: run.template operator()<1, 2, 0>(); break;
    case 19: run.template operator()<2, 0, 1>(); break;
    default: run.template operator()<2, 1, 0>(); break;
  }
  std::copy_n(q, 4, orientation.coeffs().data());
  std::copy_n(momentum, 3, bodyMomentum.data());
}

// The turn about L by |L| t / I: the flow of |L|^2 / (2 I), under which the body-frame momentum
// stands still. It commutes with every other part of the motion.
void turnAboutMomentum(Quat& orientation, const Vec3& bodyMomentum, double inertia, double t) {
  const double momentum = bodyMomentum.norm();
  if (!(momentum > 0.0)) return;
  // A resting body's turn is micro-radians: its sine and cosine come from the series.
  const SineCosine half = sineCosine(0.5 * t * momentum / inertia);
  const Vec3 axis = (half.sine / momentum) * bodyMomentum;
  orientation = orientation * Quat(half.cosine, axis.x(), axis.y(), axis.z());
}

// The axis whose moment differs from the other two, equal, ones; -1 unless exactly two are equal.
int symmetryAxis(const Vec3& principalInertia) {
  const double x = principalInertia.x(), y = principalInertia.y(), z = principalInertia.z();
  if (x == y && y != z) return 2;
  if (x == z && x != y) return 1;
  if (y == z && x != y) return 0;
  return -1;
}

void turnAboutAxis(Quat& orientation, Vec3& bodyMomentum, double axisRate, int axis, double t) {
  double* q = orientation.coeffs().data();
  double* momentum = bodyMomentum.data();
  switch (axis) {
    case 0: turnAbout<0>(q, momentum, axisRate, t); break;
    case 1: turnAbout<1>(q, momentum, axisRate, t); break;
    default: turnAbout<2>(q, momentum, axisRate, t); break;
  }
}

// A body with two equal moments I and a third I_s about axis s: H = |L|^2 / (2 I) +
// (1/I_s - 1/I) L_s^2 / 2, two flows that commute (|L| is kept by both, L_s by both), so their
// product is the exact torque-free motion: a turn about the axis of symmetry and one about L.
void symmetricFreeRotation(Quat& orientation, Vec3& bodyMomentum, const Vec3& principalInertia,
                           int axis, double h) {
  const double pair = principalInertia[(axis + 1) % 3];
  const double own = principalInertia[axis];
  // 1/I_s - 1/I, written so that nearly equal moments do not cancel.
  turnAboutAxis(orientation, bodyMomentum, (pair - own) / (own * pair), axis, h);
  turnAboutMomentum(orientation, bodyMomentum, pair, h);
}

}  // namespace

void splitFreeRotation(Quat& orientation, Vec3& omega, const Vec3& principalInertia, double h,
                       int order, const SplittingAxes& axes) {
  Vec3 bodyMomentum = principalInertia.cwiseProduct(orientation.conjugate() * omega);
  if (const int axis = symmetryAxis(principalInertia); axis >= 0) {
    // A cone or a square-ended box: the splitting's error is the commutator of its parts, and
    // this body's two parts commute, so two turns give the exact motion at any order asked.
    symmetricFreeRotation(orientation, bodyMomentum, principalInertia, axis, h);
  } else if (order == 4) {
    // Yoshida's triple jump: weights w1, w0, w1 with 2 w1 + w0 = 1 cancel the third-order error.
    const double cubeRootTwo = std::cbrt(2.0);
    const double outer = 1.0 / (2.0 - cubeRootTwo);
    const double inner = 1.0 - 2.0 * outer;
    strangSteps(orientation, bodyMomentum, principalInertia, h, axes,
                std::array<double, 3>{outer, inner, outer});
  } else {
    strangSteps(orientation, bodyMomentum, principalInertia, h, axes, std::array<double, 1>{1.0});
  }
  orientation.normalize();
  omega = orientation * bodyMomentum.cwiseQuotient(principalInertia);
}

namespace {

// Kahan and Li's symmetric 15-stage composition of order 8 ("s15odr8"): seven weights, the
// eighth in the middle, which is whatever makes the weights sum to one, and the first seven
// mirrored.
constexpr std::array<double, 7> kOrder8Weights = {
    0.74167036435061295344822780,  -0.40910082580003159399730010, 0.19075471029623837995387626,
    -0.57386247111608226665638773, 0.29906418130365592384446354,  0.33462491824529818378495798,
    0.31529309239676659663205666,
};

constexpr std::array<double, 15> kOrder8Stages = [] {
  std::array<double, 15> stages{};
  double middle = 1.0;
  for (std::size_t i = 0; i < kOrder8Weights.size(); ++i) {
    stages[i] = stages[stages.size() - 1 - i] = kOrder8Weights[i];
    middle -= 2.0 * kOrder8Weights[i];
  }
  stages[kOrder8Weights.size()] = middle;
  return stages;
}();

// The remainder's two axis terms through the composition, in place: each Strang stage is
// outer(w/2) inner(w) outer(w/2), and the outer half-turns of neighbouring stages are merged into
// one, so the 15 stages cost 31 turns.
template <int Smallest, int Largest>
void composeRemainder(Quat& orientation, Vec3& bodyMomentum, double outerRate, double innerRate,
                      double h) {
  double q[4], momentum[3];
  std::copy_n(orientation.coeffs().data(), 4, q);
  std::copy_n(bodyMomentum.data(), 3, momentum);
  double pending = 0.0;
  for (const double weight : kOrder8Stages) {
    const double t = weight * h;
    turnAbout<Smallest>(q, momentum, outerRate, pending + 0.5 * t);
    turnAbout<Largest>(q, momentum, innerRate, t);
    pending = 0.5 * t;
  }
  turnAbout<Smallest>(q, momentum, outerRate, pending);
  std::copy_n(q, 4, orientation.coeffs().data());
  std::copy_n(momentum, 3, bodyMomentum.data());
}

}  // namespace

void integrateFreeRotation(Quat& orientation, Vec3& omega, const Vec3& principalInertia, double h) {
  // H = |L|^2 / 2 I_m + sum over the other two axes of (1/I_i - 1/I_m) L_i^2 / 2, with I_m the
  // median moment. |L|^2 is invariant under every part, so its flow (a turn about L by
  // |L| h / I_m) commutes with the rest and is applied once, exactly; only the small remainder,
  // two axis terms, goes through the composition.
  //
  // Sorted by moment, ties in axis order: an insertion sort of three, as std::stable_sort would
  // sort them but without the buffer it asks the heap for at every call.
  std::array<int, 3> byMoment = {0, 1, 2};
  const auto lighter = [&](int a, int b) { return principalInertia[a] < principalInertia[b]; };
  if (lighter(byMoment[1], byMoment[0])) std::swap(byMoment[0], byMoment[1]);
  if (lighter(byMoment[2], byMoment[1])) {
    std::swap(byMoment[1], byMoment[2]);
    if (lighter(byMoment[1], byMoment[0])) std::swap(byMoment[0], byMoment[1]);
  }
  const int smallest = byMoment[0], median = byMoment[1], largest = byMoment[2];
  const double reference = principalInertia[median];
  Vec3 bodyMomentum = principalInertia.cwiseProduct(orientation.conjugate() * omega);
  // 1/I_i - 1/I_m, written so that nearly equal moments do not cancel.
  const double outerRate =
      (reference - principalInertia[smallest]) / (principalInertia[smallest] * reference);
  const double innerRate =
      (reference - principalInertia[largest]) / (principalInertia[largest] * reference);
  if (outerRate == 0.0 || innerRate == 0.0) {
    // Two moments are equal, and the remainder is one axis term, which the composition would
    // only carry through its 31 turns in pieces summing to the whole.
    turnAboutAxis(orientation, bodyMomentum, outerRate == 0.0 ? innerRate : outerRate,
                  outerRate == 0.0 ? largest : smallest, h);
  } else {
    switch (3 * smallest + largest) {
      case 1: composeRemainder<0, 1>(orientation, bodyMomentum, outerRate, innerRate, h); break;
      case 2: composeRemainder<0, 2>(orientation, bodyMomentum, outerRate, innerRate, h); break;
      case 3: composeRemainder<1, 0>(orientation, bodyMomentum, outerRate, innerRate, h); break;
      case 5: composeRemainder<1, 2>(orientation, bodyMomentum, outerRate, innerRate, h); break;
      case 6: composeRemainder<2, 0>(orientation, bodyMomentum, outerRate, innerRate, h); break;
      default: composeRemainder<2, 1>(orientation, bodyMomentum, outerRate, innerRate, h); break;
    }
  }
  turnAboutMomentum(orientation, bodyMomentum, reference, h);
  orientation.normalize();
  omega = orientation * bodyMomentum.cwiseQuotient(principalInertia);
}

SplittingAxes defaultSplittingAxes(const Vec3& principalInertia, int order) {
  int largest = 0;
  int smallest = 0;
  for (int i = 1; i < 3; ++i) {
    if (principalInertia[i] > principalInertia[largest]) largest = i;
    if (principalInertia[i] < principalInertia[smallest]) smallest = i;
  }
  if (largest == smallest) {
    return {0, 1, 2};
  }
  const int intermediate = 3 - largest - smallest;
  return order == 4 ? SplittingAxes{smallest, largest, intermediate}
                    : SplittingAxes{smallest, intermediate, largest};
}

void World::integrateVelocities(double h) {
  const bool gyroscopic = settings_.angularIntegrator == AngularIntegrator::ImplicitGyroscopic;
  for (const std::uint32_t i : substepped_) {
    Body& b = slots_[i].body;
    if (!b.isDynamic()) continue;
    b.linearVelocity_ += h * (b.inverseMass_ * b.force_ + b.gravityScale_ * settings_.gravity);
    b.angularVelocity_ += h * (b.inverseInertiaWorld_ * b.torque_);
    if (gyroscopic && !b.isotropic_) {
      b.angularVelocity_ =
          implicitGyroscopicStep(b.orientation_, b.principalInertia_, b.angularVelocity_, h);
    }
  }
}

void World::integratePositions(double h) {
  const AngularIntegrator integrator = settings_.angularIntegrator;
  const bool splits =
      integrator == AngularIntegrator::Symplectic2 || integrator == AngularIntegrator::Symplectic4;
  for (const std::uint32_t i : substepped_) {
    Body& b = slots_[i].body;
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
  substepped_.clear();
  for (std::uint32_t i = 0; i < slots_.size(); ++i) {
    const Body& b = slots_[i].body;
    if (slots_[i].alive && b.type_ != BodyType::Static && !b.asleep_ && !freeBody_[i]) {
      substepped_.push_back(i);
    }
  }
  return !substepped_.empty();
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

}  // namespace tumble
