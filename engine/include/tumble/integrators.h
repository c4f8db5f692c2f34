#pragma once
// The angular integrators, as pure functions of one body's state so that they can be tested and
// compared on their own. The world calls them; see docs/theory.md for the derivations.
//
// All angular velocities here are in world space, as the body stores them. `principalInertia` is
// the body-frame diagonal inertia about the centre of mass.

#include <array>

#include "tumble/math.h"

namespace tumble {

/// How angular velocity responds to torque and to the gyroscopic term `-w x (I w)`.
enum class AngularIntegrator {
  /// The angular-motion chapter's semi-implicit Euler, `w += h I_w^-1 tau`, no gyroscopic term.
  /// Exact only for isotropic inertia: an unequal box never shows the Dzhanibekov flip.
  Tutorial,
  /// One Newton step of the implicit gyroscopic update in body space. Stable at any spin and
  /// slightly dissipative; keeps |L| only approximately.
  ImplicitGyroscopic,
  /// Free rotation split into exact rotations about the principal axes (Strang, second order):
  /// world angular momentum kept to round-off, energy bounded; a body with two equal moments
  /// moves exactly. Bodies in contact take it every substep; a body that touches nothing moves
  /// once per step with `integrateFreeRotation`.
  Symplectic2,
  /// Yoshida's fourth-order composition of three Symplectic2 steps for bodies in contact; a body
  /// that touches nothing moves once per step with `integrateFreeRotation`, as under Symplectic2.
  Symplectic4,
};

/// How orientation follows angular velocity (for the integrators that do not rotate the body
/// themselves: Tutorial and ImplicitGyroscopic).
enum class RotationUpdate {
  ExponentialMap,  ///< q <- [cos(|w|h/2), sin(|w|h/2) w/|w|] q, exact for constant w
  Tutorial,        ///< q <- normalize(q + h/2 [w,0] q), which turns |w|h into 2 atan(|w|h/2)
};

/// How damping scales velocity over a step of length dt.
enum class DampingModel {
  Exponential,  ///< v <- v exp(-c dt): the same decay whatever dt is
  PerFrame,     ///< v <- v (1 - c dt), the chapter's per-frame factor: depends on dt
};

/// The order of principal axes in a symmetric splitting step: {a, b, c} runs
/// a(h/2) b(h/2) c(h) b(h/2) a(h/2). Each entry is 0 (x), 1 (y) or 2 (z), all different.
using SplittingAxes = std::array<int, 3>;

/// Orientation after `h` seconds of constant world angular velocity `omega`.
Quat integrateOrientation(const Quat& orientation, const Vec3& omega, double h,
                          RotationUpdate update);

/// One Newton step of `I_b (w - w0) + h w x (I_b w) = 0` in body space; returns the new world
/// angular velocity. Torque must already be in `omega`.
Vec3 implicitGyroscopicStep(const Quat& orientation, const Vec3& principalInertia,
                            const Vec3& omega, double h);

/// Advances a torque-free rigid body by `h`: orientation and world angular velocity together.
/// `order` is 2 or 4. A body with exactly two equal moments moves by its exact motion, whatever
/// `order` and `axes` say.
void splitFreeRotation(Quat& orientation, Vec3& omega, const Vec3& principalInertia, double h,
                       int order, const SplittingAxes& axes);

/// Advances a torque-free rigid body by a whole step `h` to round-off for |w| h up to about 0.1
/// (docs/theory.md, "Free flight"): the turn about L by |L| h / I_median applied exactly, and the
/// remainder, two exact axis turns, composed to eighth order (Kahan and Li, 15 stages). World
/// angular momentum is kept to round-off at any step; it is the method of contact-free bodies.
void integrateFreeRotation(Quat& orientation, Vec3& omega, const Vec3& principalInertia, double h);

/// The axis order that measured best (docs/theory.md, "Splitting order"): the axis of smallest
/// moment outermost in both; the largest in the middle at second order, the intermediate one in
/// the middle at fourth order.
SplittingAxes defaultSplittingAxes(const Vec3& principalInertia, int order);

/// Multiplies velocity by the model's factor for a step of `dt` at damping rate `c` (1/s).
double dampingFactor(DampingModel model, double c, double dt);

}  // namespace tumble
