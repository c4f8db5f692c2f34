// The intermediate-axis (Dzhanibekov) box: full sides 1 x 2 x 3 m, 1 kg, no gravity, spun at
// (0.01, 5, 0.01) rad/s. Each method is run for 60 s at dt = 1/60 and compared with a
// reference integrated by RK4 at dt = 1e-4 (its own error is below 1e-12 here: the step is 167x
// smaller and RK4's error falls as the fourth power).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "free_rotation_reference.h"
#include "tumble/world.h"

namespace tumble {
namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr int kSteps = 3600;  // 60 s
constexpr int kStepsTo20s = 1200;
const Vec3 kHalfExtents(0.5, 1.0, 1.5);
const Vec3 kSpin(0.01, 5.0, 0.01);

const Vec3 kInertia = solidCuboidMass(1.0, kHalfExtents).principalInertia;

struct Trajectory {
  std::vector<Quat> orientations;  // one per step, starting at t = 0
  double maxEnergyDrift = 0.0;     // relative
  double maxMomentumDrift = 0.0;   // |L - L0| / |L0|
  bool energyEverRose = false;
};

// Runs `step` (which advances orientation and world angular velocity by kDt) for 60 s from the
// box at rest in the world's axes, spun at kSpin.
template <typename Step>
Trajectory run(Step step) {
  Quat q = Quat::Identity();
  Vec3 omega = kSpin;
  auto energy = [&] {
    const Vec3 bodyOmega = q.conjugate() * omega;
    return 0.5 * bodyOmega.dot(kInertia.cwiseProduct(bodyOmega));
  };
  auto momentum = [&] { return Vec3(q * kInertia.cwiseProduct(q.conjugate() * omega)); };
  const double e0 = energy();
  const Vec3 l0 = momentum();
  Trajectory run;
  run.orientations.push_back(q);
  double previous = e0;
  for (int i = 0; i < kSteps; ++i) {
    step(q, omega);
    const double e = energy();
    run.maxEnergyDrift = std::max(run.maxEnergyDrift, std::abs(e - e0) / e0);
    run.maxMomentumDrift = std::max(run.maxMomentumDrift, (momentum() - l0).norm() / l0.norm());
    // A few ulps of allowance: "never rises" is about the method, not about round-off.
    if (e > previous * (1.0 + 1e-14)) run.energyEverRose = true;
    previous = e;
    run.orientations.push_back(q);
  }
  return run;
}

// The box in a world with these settings (gravity off): it touches nothing.
Trajectory simulate(WorldSettings settings) {
  settings.gravity.setZero();
  World world(settings);
  BodyDef def;
  def.shape = collision::Box{kHalfExtents};
  def.mass = 1.0;
  def.angularVelocity = kSpin;
  const BodyId id = world.createBody(def);
  return run([&](Quat& q, Vec3& omega) {
    world.step(kDt);
    q = world.body(id).orientation();
    omega = world.body(id).angularVelocity();
  });
}

Trajectory simulate(AngularIntegrator integrator) {
  WorldSettings settings;
  settings.substeps = 1;  // the integrator alone at dt = 1/60, as the figures in docs/theory.md
  settings.angularIntegrator = integrator;
  return simulate(settings);
}

// The splitting step itself at dt = 1/60: in a world a body that touches nothing takes the
// free-flight method instead, so the substep method is driven directly.
Trajectory simulateSplitting(int order, const SplittingAxes& axes) {
  return run(
      [&](Quat& q, Vec3& omega) { splitFreeRotation(q, omega, kInertia, kDt, order, axes); });
}

Trajectory simulateSplitting(int order) {
  return simulateSplitting(order, defaultSplittingAxes(kInertia, order));
}

const std::vector<catalog::RotationState>& reference() {
  static const std::vector<catalog::RotationState> trajectory = [] {
    catalog::RotationState start;
    start.bodyOmega = kSpin;  // the body starts aligned with the world
    return catalog::referenceTrajectory(start, kInertia, kSteps * kDt, kDt, 1e-4);
  }();
  return trajectory;
}

// The long axis (body y) flips against the world y axis, along which L points.
std::vector<double> flips(const std::vector<Quat>& orientations) {
  return catalog::flipTimes(orientations.size(), kDt, Vec3::UnitY(), Vec3::UnitY(),
                            [&](std::size_t i) { return orientations[i]; });
}

std::vector<double> referenceFlips() {
  const auto& ref = reference();
  return catalog::flipTimes(ref.size(), kDt, Vec3::UnitY(), Vec3::UnitY(),
                            [&](std::size_t i) { return ref[i].orientation; });
}

double degreesFromReferenceAt20s(const Trajectory& run) {
  return run.orientations[kStepsTo20s].angularDistance(reference()[kStepsTo20s].orientation) *
         180.0 / std::numbers::pi;
}

double periodError(const Trajectory& run) {
  const double expected = catalog::meanInterval(referenceFlips());
  return std::abs(catalog::meanInterval(flips(run.orientations)) - expected) / expected;
}

TEST(Dzhanibekov, ReferenceFlipsSeveralTimes) {
  // Guards the test itself: a reference that never flips would make the period checks vacuous.
  EXPECT_GE(referenceFlips().size(), 6u);
}

TEST(Dzhanibekov, FreeFlightAtTheDefaults) {
  // Eight substeps by default, but a body that touches nothing moves once per step.
  const Trajectory run = simulate(WorldSettings{});
  EXPECT_LT(run.maxMomentumDrift, 1e-10);
  EXPECT_LT(run.maxEnergyDrift, 1e-10);
  EXPECT_EQ(flips(run.orientations).size(), referenceFlips().size());
  EXPECT_LT(periodError(run), 1e-4);
  EXPECT_LT(degreesFromReferenceAt20s(run), 1e-4);
}

TEST(Dzhanibekov, FreeFlightIsTheSameUnderBothSplittingSettings) {
  WorldSettings fourth;
  fourth.angularIntegrator = AngularIntegrator::Symplectic4;
  fourth.substeps = 3;
  const Trajectory a = simulate(WorldSettings{});
  const Trajectory b = simulate(fourth);
  for (std::size_t i = 0; i < a.orientations.size(); ++i) {
    ASSERT_EQ(a.orientations[i].coeffs(), b.orientations[i].coeffs()) << "step " << i;
  }
}

TEST(Dzhanibekov, SecondOrderSplitting) {
  const Trajectory run = simulateSplitting(2);
  EXPECT_LT(run.maxMomentumDrift, 1e-10);
  EXPECT_LT(run.maxEnergyDrift, 1e-4);
  EXPECT_EQ(flips(run.orientations).size(), referenceFlips().size());
  EXPECT_LT(periodError(run), 0.01);
  EXPECT_LT(degreesFromReferenceAt20s(run), 0.05);
}

TEST(Dzhanibekov, FourthOrderSplitting) {
  const Trajectory run = simulateSplitting(4);
  EXPECT_LT(run.maxMomentumDrift, 1e-10);
  EXPECT_LT(run.maxEnergyDrift, 3e-7);
  EXPECT_EQ(flips(run.orientations).size(), referenceFlips().size());
  EXPECT_LT(periodError(run), 0.01);
  EXPECT_LT(degreesFromReferenceAt20s(run), 0.01);
}

TEST(Dzhanibekov, ImplicitGyroscopicFlipsAndNeverGainsEnergy) {
  const Trajectory run = simulate(AngularIntegrator::ImplicitGyroscopic);
  EXPECT_GE(flips(run.orientations).size(), 6u);
  EXPECT_FALSE(run.energyEverRose);
  // It is dissipative: the price of its unconditional stability.
  EXPECT_GT(run.maxEnergyDrift, 0.0);
}

TEST(Dzhanibekov, TutorialIntegratorNeverFlips) {
  // Without the gyroscopic term the world angular velocity never changes, so the box just spins
  // about y forever: the chapter's integrator cannot show the effect.
  const Trajectory run = simulate(AngularIntegrator::Tutorial);
  EXPECT_TRUE(flips(run.orientations).empty());
  EXPECT_GT(run.maxMomentumDrift, 1e-4);  // and L is not conserved
}

TEST(Dzhanibekov, SplittingOrderChangesTheError) {
  // Same body, same step, another axis order: the default is measurably better (docs/theory.md).
  const Trajectory other = simulateSplitting(2, SplittingAxes{0, 2, 1});
  const Trajectory best = simulateSplitting(2);
  const Quat& expected = reference()[kStepsTo20s].orientation;
  EXPECT_GT(other.orientations[kStepsTo20s].angularDistance(expected),
            5.0 * best.orientations[kStepsTo20s].angularDistance(expected));
}

}  // namespace
}  // namespace tumble
