// Rolling resistance and spinning friction against the rigid-body answers they imply.

#include <gtest/gtest.h>

#include <cmath>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::ball;
using testing::groundSlab;

constexpr double kDt = 1.0 / 60.0;
constexpr double kG = 9.81;

TEST(RollingResistance, ARollingSphereStopsWhereTheTorqueSays) {
  // The load acts b ahead of the contact: torque b m g against rolling. Rolling without slip,
  // (m + I / r^2) a = -b m g / r, so a = -(5/7) b g / r for a solid sphere; from v0 it stops
  // after v0^2 / (2 |a|). b = 5 mm, r = 0.5 m, v0 = 1 m/s: |a| = 0.0701 m/s^2, 7.13 m.
  World world;
  world.createBody(groundSlab(0.5));
  BodyDef def = ball(Vec3(0.0, 0.5, 0.0));
  def.rollingResistance = 0.005;
  def.linearVelocity = Vec3(1.0, 0.0, 0.0);
  def.angularVelocity = Vec3(0.0, 0.0, -1.0 / 0.5);  // already rolling
  const BodyId id = world.createBody(def);
  const double deceleration = 5.0 / 7.0 * 0.005 * kG / 0.5;
  for (int i = 0; i < 60 * 20; ++i) world.step(kDt);
  EXPECT_NEAR(world.body(id).position().x() / (1.0 / (2.0 * deceleration)), 1.0, 0.02);
  EXPECT_LT(world.body(id).linearVelocity().norm(), 1e-3);
  EXPECT_LT(world.body(id).angularVelocity().norm(), 2e-3);
}

TEST(RollingResistance, WithoutItASphereRollsOn) {
  World world;
  world.createBody(groundSlab(0.5));
  BodyDef def = ball(Vec3(0.0, 0.5, 0.0));
  def.linearVelocity = Vec3(1.0, 0.0, 0.0);
  def.angularVelocity = Vec3(0.0, 0.0, -2.0);
  const BodyId id = world.createBody(def);
  for (int i = 0; i < 60 * 5; ++i) world.step(kDt);
  EXPECT_NEAR(world.body(id).linearVelocity().x(), 1.0, 1e-3);
}

TEST(SpinningFriction, ASpinningSphereStopsWhenTheTorqueSays) {
  // Torque mu_s m g about the normal against I = 2/5 m r^2: alpha = mu_s g / (0.4 r^2); from
  // w0 = 10 rad/s with mu_s = 5 mm, r = 0.5 m: alpha = 0.4905 rad/s^2, stops after 20.4 s.
  World world;
  world.createBody(groundSlab(0.5));
  BodyDef def = ball(Vec3(0.0, 0.5, 0.0));
  def.spinningFriction = 0.005;
  def.angularVelocity = Vec3(0.0, 10.0, 0.0);
  const BodyId id = world.createBody(def);
  const double alpha = 0.005 * kG / (0.4 * 0.25);
  for (int i = 0; i < 60 * 10; ++i) world.step(kDt);
  EXPECT_NEAR(world.body(id).angularVelocity().y(), 10.0 - alpha * 10.0, 0.02 * alpha * 10.0);
  double stopped = 0.0;
  for (int i = 1; i <= 60 * 20 && stopped == 0.0; ++i) {
    world.step(kDt);
    if (std::abs(world.body(id).angularVelocity().y()) < 1e-3) stopped = 10.0 + i * kDt;
  }
  EXPECT_NEAR(stopped / (10.0 / alpha), 1.0, 0.02);
  // In place, not wandering.
  EXPECT_LT((world.body(id).position() - Vec3(0.0, 0.5, 0.0)).norm(), 1e-3);
}

}  // namespace
}  // namespace tumble
