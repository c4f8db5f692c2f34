#pragma once

#include <optional>

#include "tumble/integrators.h"
#include "tumble/math.h"

namespace tumble {

/// How contacts are resolved (docs/solver.md compares them on the same scenes).
enum class ContactSolver {
  /// The classic baseline: one pass per step of sequential impulses with accumulated clamping,
  /// warm starting, and Baumgarte position correction beyond a slop.
  SequentialImpulse,
  /// Substepped soft contacts (a spring of `contactHertz` with `contactDampingRatio`), then a
  /// relaxation pass without bias so that position correction adds no energy, then restitution.
  SoftStep,
};

/// Per-world choices. The defaults are the correct physics; `tutorialSettings()` reproduces the
/// angular-motion chapter exactly.
struct WorldSettings {
  Vec3 gravity = Vec3(0.0, -9.81, 0.0);  ///< m/s^2
  int substeps = 8;                      ///< each step of dt runs this many substeps of dt/n
  /// How angular velocity answers torque and the gyroscopic term.
  AngularIntegrator angularIntegrator = AngularIntegrator::Symplectic2;
  /// How orientation follows angular velocity; the symplectic integrators rotate bodies themselves.
  RotationUpdate rotationUpdate = RotationUpdate::ExponentialMap;
  /// How the bodies' linear and angular damping rates (1/s) turn into a velocity factor per step.
  DampingModel dampingModel = DampingModel::Exponential;
  /// Axis order for the symplectic splitting; unset picks `defaultSplittingAxes` per body.
  std::optional<SplittingAxes> splittingAxes;

  ContactSolver contactSolver = ContactSolver::SoftStep;  ///< how contacts are resolved
  int iterations = 1;                                     ///< velocity iterations per substep
  int relaxIterations = 1;  ///< soft step: iterations of the bias-free relax pass
  /// soft step: contact stiffness, Hz (at most 1/8 of the substep rate)
  double contactHertz = 60.0;
  double contactDampingRatio = 10.0;  ///< soft step: contact damping ratio, unitless
  double maxPushVelocity = 3.0;       ///< m/s, the fastest that penetration is pushed out
  /// sequential impulse: fraction of penetration fixed per step
  double baumgarte = 0.2;
  double linearSlop = 0.005;          ///< m of penetration left alone, so resting contact is quiet
  double restitutionThreshold = 1.0;  ///< m/s approach speed below which nothing bounces
  /// Island sleeping: a group of touching bodies that has all stayed slower than the sleep
  /// speeds for `sleepTime` stops being simulated until something wakes it.
  bool sleeping = false;
  double sleepLinearSpeed = 0.05;  ///< m/s, below which a body counts as resting
  double sleepAngularSpeed = 0.1;  ///< rad/s, below which a body counts as resting
  double sleepTime = 0.5;          ///< s a whole island must rest before it sleeps

  /// Threads the step may use (for the narrowphase; the rest runs on the calling thread): 1
  /// none beyond the caller, 0 every core, n at most n (up to collision::kMaxThreads, 256).
  /// The states are the same, bit for bit, for any count, so it is how a process runs the
  /// world, not part of it: scenes and snapshots do not store it.
  int threads = 0;
};

/// The chapter's integrator, orientation update and damping: for comparison and teaching.
inline WorldSettings tutorialSettings() {
  WorldSettings settings;
  settings.angularIntegrator = AngularIntegrator::Tutorial;
  settings.rotationUpdate = RotationUpdate::Tutorial;
  settings.dampingModel = DampingModel::PerFrame;
  return settings;
}

/// Throws tumble::Error naming the setting that is out of range.
void validate(const WorldSettings& settings);

/// Largest accepted time step, s. Anything longer is a unit mistake (milliseconds passed as
/// seconds), not a simulation anyone can trust. Steps longer than kLongestContactStep are taken
/// in equal pieces no longer than it, so contacts hold at every accepted step.
inline constexpr double kMaxTimeStep = 1.0;
/// Longest step solved in one piece, s (20 Hz): at the default settings a tower of ten cubes
/// stands at 20 Hz, topples at 10 Hz and falls through its floor at 2 Hz.
inline constexpr double kLongestContactStep = 0.05;
/// Largest accepted substep count per step.
inline constexpr int kMaxSubsteps = 1000;

}  // namespace tumble
