// Bodies that touch nothing move once per step: the substeps' linear motion in closed form, the
// rotation by the free-flight method, torque as two half kicks. Bodies that touch something are
// still substepped.

#include <gtest/gtest.h>

#include "free_rotation_reference.h"
#include "support/bodies.h"
#include "tumble/integrators.h"
#include "tumble/mass_properties.h"
#include "tumble/world.h"

namespace tumble {
namespace {

BodyDef spinningBox() {
  BodyDef def;
  def.shape = collision::Box{Vec3(0.5, 1.0, 1.5)};
  def.mass = 2.0;
  def.position = Vec3(1.0, 20.0, -0.5);
  def.linearVelocity = Vec3(1.0, 4.0, -2.0);
  def.angularVelocity = Vec3(0.3, 5.0, -0.2);
  def.gravityScale = 0.5;
  def.linearDamping = 0.1;
  def.angularDamping = 0.05;
  return def;
}

struct State {
  Vec3 position, linearVelocity, angularVelocity;
  Quat orientation;
};

State stateOf(const Body& b) {
  return {b.position(), b.linearVelocity(), b.angularVelocity(), b.orientation()};
}

// The box pushed and turned every step, so force, torque, gravity scale and damping all act.
State pushedBoxAfterOneSecond(const WorldSettings& settings) {
  World world(settings);
  const BodyId id = world.createBody(spinningBox());
  for (int i = 0; i < 60; ++i) {
    // Force and torque given apart: through addForceAtPosition the lever would carry the
    // position's round-off, which does depend on the substep count.
    world.addForce(id, Vec3(0.5, 1.0, 0.25));
    world.addTorque(id, world.body(id).orientation() * Vec3(0.2, -0.4, 0.9));
    world.step(1.0 / 60.0);
  }
  return stateOf(world.body(id));
}

TEST(FreeFlight, RotationIgnoresTheSubstepCount) {
  WorldSettings one;
  one.substeps = 1;
  WorldSettings many;
  many.substeps = 8;
  const State a = pushedBoxAfterOneSecond(one);
  const State b = pushedBoxAfterOneSecond(many);
  EXPECT_EQ(a.angularVelocity, b.angularVelocity);
  EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
  EXPECT_EQ(a.linearVelocity, b.linearVelocity);
}

TEST(FreeFlight, LinearMotionIsTheSubstepsInClosedForm) {
  // n substeps of semi-implicit Euler under constant a: v exact, x = exact + a h t / 2 with h the
  // substep, the same as a body in contact gets, so moving in and out of contact adds no energy.
  const double dt = 1.0 / 60.0;
  const int steps = 120;
  World world;  // the defaults: eight substeps
  BodyDef def;
  def.shape = collision::Sphere{0.25};
  def.mass = 2.0;
  def.position = Vec3(0.0, 10.0, 0.0);
  def.linearVelocity = Vec3(1.0, 4.0, 0.0);
  def.gravityScale = 0.5;
  const BodyId id = world.createBody(def);
  const Vec3 force(3.0, 0.0, -1.0);
  for (int i = 0; i < steps; ++i) {
    world.addForce(id, force);
    world.step(dt);
  }
  const double t = steps * dt, h = dt / world.settings().substeps;
  const Vec3 a = force / world.body(id).mass() + 0.5 * world.settings().gravity;
  const Vec3 exact = def.position + def.linearVelocity * t + 0.5 * a * t * t;
  EXPECT_TRUE(world.body(id).linearVelocity().isApprox(def.linearVelocity + a * t, 1e-13));
  EXPECT_TRUE(world.body(id).position().isApprox(exact + 0.5 * a * h * t, 1e-13));
}

// The body's own angular momentum, about its centre of mass.
Vec3 spinOf(const Body& b) { return b.angularMomentum() - b.position().cross(b.linearMomentum()); }

TEST(FreeFlight, TorqueChangesWorldMomentumByExactlyDtTau) {
  WorldSettings settings;
  settings.gravity.setZero();
  World world(settings);
  BodyDef def = spinningBox();
  def.angularDamping = 0.0;  // damping would scale L as well
  const BodyId id = world.createBody(def);
  const Vec3 start = spinOf(world.body(id));
  const Vec3 torque(0.4, -0.3, 0.7);
  for (int i = 0; i < 120; ++i) {
    world.addTorque(id, torque);
    world.step(1.0 / 60.0);
  }
  EXPECT_TRUE(spinOf(world.body(id)).isApprox(start + 2.0 * torque, 1e-12))
      << spinOf(world.body(id)).transpose();
}

TEST(FreeFlight, ABodyThatTouchesSomethingIsStillSubstepped) {
  // A box spinning on the ground beside a free one: the touching box's rotation depends on the
  // substep count (the solver runs per substep), the free box's does not.
  auto run = [](int substeps) {
    WorldSettings settings;
    settings.substeps = substeps;
    World world(settings);
    world.createBody(testing::groundSlab());
    BodyDef resting = testing::cube(Vec3(0.0, 0.49, 0.0));
    resting.angularVelocity = Vec3(0.0, 0.0, 1.0);
    const BodyId touching = world.createBody(resting);
    const BodyId free = world.createBody(spinningBox());
    for (int i = 0; i < 30; ++i) world.step(1.0 / 60.0);
    return std::pair(stateOf(world.body(touching)), stateOf(world.body(free)));
  };
  const auto [touching1, free1] = run(1);
  const auto [touching8, free8] = run(8);
  EXPECT_NE(touching1.orientation.coeffs(), touching8.orientation.coeffs());
  EXPECT_EQ(free1.orientation.coeffs(), free8.orientation.coeffs());
  EXPECT_EQ(free1.angularVelocity, free8.angularVelocity);
}

TEST(FreeFlight, AFastBodyIsCaughtBeforeItReachesTheWall) {
  // 30 m/s covers 0.5 m in a step: the speculative margin reaches the wall 0.3 m ahead before
  // the step, so the ball is in contact from the start and is substepped and stopped.
  World world;
  BodyDef wall;
  wall.type = BodyType::Static;
  wall.shape = collision::Box{Vec3(0.05, 2.0, 2.0)};
  wall.position = Vec3(0.6, 0.0, 0.0);
  world.createBody(wall);
  BodyDef ball = testing::ball(Vec3::Zero(), 0.25);
  ball.linearVelocity = Vec3(30.0, 0.0, 0.0);
  ball.gravityScale = 0.0;
  const BodyId id = world.createBody(ball);
  world.step(1.0 / 60.0);
  EXPECT_GT(world.solvedContactPoints(), 0u);
  for (int i = 0; i < 10; ++i) world.step(1.0 / 60.0);
  EXPECT_LT(world.body(id).position().x(), 0.55 - 0.25 + 0.01);
}

TEST(FreeFlight, TheTutorialSettingsKeepTheChaptersSubsteps) {
  // The chapter's scheme integrates every body per substep: the substep count shows.
  WorldSettings one = tutorialSettings();
  one.substeps = 1;
  WorldSettings many = tutorialSettings();
  many.substeps = 8;
  EXPECT_NE(pushedBoxAfterOneSecond(one).orientation.coeffs(),
            pushedBoxAfterOneSecond(many).orientation.coeffs());
}

// A body in contact turns by the split rotation every substep, mostly by micro-radians, where its
// sines and cosines come from a series rather than libm. Spun about its intermediate axis alone
// (the middle turn of the splitting), it turns steadily, by two half turns a step; after 1,200 of
// them the box must be where the exact rotation puts it. At 0.2 rad/s each turn's half angle is
// 8e-4 rad, near the short series' bound, where a wrong term would show most; at 2 rad/s it lies
// between that bound and the long series' (8e-3 rad), and at 20 rad/s past both, where libm is
// called.
TEST(FreeFlight, ASplitTurnAboutOneAxisIsTheExactRotation) {
  const Vec3 inertia = solidCuboidMass(1.0, Vec3(0.5, 1.0, 1.5)).principalInertia;
  const double dt = 1.0 / 60.0;
  const SplittingAxes axes = defaultSplittingAxes(inertia, 2);
  ASSERT_EQ(axes[1], 1);  // y, the intermediate axis, turns by 0.5 dt twice a step
  for (const double rate : {0.2, 2.0, 20.0}) {
    Quat q = Quat::Identity();
    Vec3 omega(0.0, rate, 0.0);
    for (int i = 0; i < 600; ++i) splitFreeRotation(q, omega, inertia, dt, 2, axes);
    const Quat exact(Eigen::AngleAxisd(rate * 600 * dt, Vec3::UnitY()));
    // Six hundred steps of round-off in a unit quaternion, and in the rate.
    EXPECT_LT(std::min((q.coeffs() - exact.coeffs()).norm(), (q.coeffs() + exact.coeffs()).norm()),
              1e-13)
        << "rate " << rate;
    EXPECT_LT((omega - Vec3(0.0, rate, 0.0)).norm(), 1e-15 * rate) << "rate " << rate;
  }
}

// A cone, or a box with a square cross-section, has two equal moments: its two parts of the
// splitting commute, so the split step is the exact motion, with no error to grow with the step.
// Against RK4 at 1e-4 s (error below 1e-12), one substep of 1/480 s, a step of 1/60 s and one of
// a tenth of a second all land on it after a second, spun off every axis at 4 rad/s: measured
// within 3.2e-13, where the split into three axis turns missed by 8e-11 to 8e-3. So does the
// free-flight method, whose composition such a body skips.
TEST(FreeFlight, ABodyWithTwoEqualMomentsTurnsExactlyAtAnyStep) {
  const Vec3 cone = solidConeMass(2.0, 0.5, 2.0).principalInertia;
  const Vec3 squareBox = solidCuboidMass(1.0, Vec3(0.5, 1.5, 0.5)).principalInertia;
  ASSERT_EQ(cone.x(), cone.z());
  ASSERT_EQ(squareBox.x(), squareBox.z());
  const Vec3 spin(1.0, 4.0, -2.0);
  const Quat start(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()));
  const auto apart = [](const Quat& a, const Quat& b) {  // q and -q are the same turn
    return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
  };
  for (const Vec3& inertia : {cone, squareBox}) {
    catalog::RotationState reference{start, start.conjugate() * spin};
    for (int i = 0; i < 10000; ++i) reference = catalog::rk4Step(reference, inertia, 1e-4);
    const Vec3 referenceOmega = reference.orientation * reference.bodyOmega;
    for (const int steps : {480, 60, 10}) {
      for (const int order : {2, 4}) {
        Quat q = start;
        Vec3 omega = spin;
        const SplittingAxes axes = defaultSplittingAxes(inertia, order);
        for (int i = 0; i < steps; ++i)
          splitFreeRotation(q, omega, inertia, 1.0 / steps, order, axes);
        EXPECT_LT(apart(q, reference.orientation), 1e-11) << steps << " steps, order " << order;
        EXPECT_LT((omega - referenceOmega).norm(), 1e-10) << steps << " steps, order " << order;
      }
      Quat q = start;
      Vec3 omega = spin;
      for (int i = 0; i < steps; ++i) integrateFreeRotation(q, omega, inertia, 1.0 / steps);
      EXPECT_LT(apart(q, reference.orientation), 1e-11) << steps << " free-flight steps";
      EXPECT_LT((omega - referenceOmega).norm(), 1e-10) << steps << " free-flight steps";
    }
  }
}

}  // namespace
}  // namespace tumble
