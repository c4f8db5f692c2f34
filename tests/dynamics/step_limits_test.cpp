// What a step promises at the edges of what it accepts: the largest time step keeps contacts,
// bodies too fast for the speculative margin and heaps past the pair budgets are reported, and a
// body that leaves the world is blamed for leaving, not for an overflow.

#include <gtest/gtest.h>

#include <cstdint>

#include "support/bodies.h"
#include "support/expect_error.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

TEST(StepLimits, AStepLongerThanTheMaximumIsRefused) {
  World world;
  world.createBody(testing::cube(Vec3(0.0, 2.0, 0.0)));
  const std::uint64_t before = stateHash(world);
  EXPECT_TRUE(throwsErrorMentioning([&] { world.step(kMaxTimeStep * 1.01); }, {"dt", "at most"}));
  EXPECT_TRUE(throwsErrorMentioning([&] { world.step(10.0); }, {"dt"}));
  EXPECT_EQ(stateHash(world), before);
}

// Stepped at 1 Hz a tower of ten cubes fell through its floor to y = -28.6 m, and at 10 Hz it
// toppled. Every accepted step must keep it standing, since a long step is taken in pieces.
class StepLimitsTower : public ::testing::TestWithParam<double> {};

TEST_P(StepLimitsTower, EveryAcceptedStepKeepsATowerStanding) {
  const double dt = GetParam();
  World world;
  world.createBody(testing::groundSlab());
  std::vector<BodyId> cubes;
  for (int i = 0; i < 10; ++i)
    cubes.push_back(world.createBody(testing::cube(Vec3(0.0, 0.5 + i, 0.0))));
  const int steps = static_cast<int>(std::lround(20.0 / dt));
  for (int i = 0; i < steps; ++i) {
    world.step(dt);
    for (std::size_t k = 0; k < cubes.size(); ++k) {
      // Each cube within 10 cm of where it started, sideways and down: a 20 Hz step with soft
      // contacts settles the tower a few centimetres, a toppled one is metres off.
      const Vec3 offset = world.body(cubes[k]).position() - Vec3(0.0, 0.5 + double(k), 0.0);
      ASSERT_LT(offset.norm(), 0.1) << "cube " << k << " at step " << i;
    }
  }
  EXPECT_FALSE(world.warnings().any());
}

INSTANTIATE_TEST_SUITE_P(Steps, StepLimitsTower,
                         ::testing::Values(kLongestContactStep, 0.1, 0.5, kMaxTimeStep));

TEST(StepLimits, ABodyTooFastForTheMarginIsReported) {
  World world;
  world.createBody(testing::groundSlab());
  const BodyId slow = world.createBody(testing::ball(Vec3(0.0, 5.0, 0.0)));
  world.step(1.0 / 60.0);
  EXPECT_FALSE(world.warnings().any());
  EXPECT_EQ(world.warnings().fastBodies, 0u);

  BodyDef bulletDef = testing::ball(Vec3(5.0, 5.0, 0.0), 0.05);
  bulletDef.linearVelocity = Vec3(0.0, -500.0, 0.0);  // 8.3 m a step at 60 Hz, the margin is 2 m
  const BodyId bullet = world.createBody(bulletDef);
  world.step(1.0 / 60.0);
  EXPECT_EQ(world.warnings().fastBodies, 1u);
  EXPECT_EQ(world.warnings().fastestBody, bullet);
  EXPECT_GE(world.warnings().fastestSpeed, 500.0);
  EXPECT_TRUE(world.warnings().any());
  EXPECT_NE(world.warnings().fastestBody, slow);
}

// 1,000 bodies at one point make 500,000 overlapping pairs (1,000 boxes took 1.36 GB and 8.8 s a
// step before the budgets). The step must stay within the pair and manifold budgets, say that it
// did, and throw nothing. Spheres keep the test quick; the budgets do not look at shapes.
TEST(StepLimits, AHeapAtOnePointStaysWithinTheBudgetsAndSaysSo) {
  WorldSettings settings;
  settings.gravity = Vec3::Zero();
  World world(settings);
  for (int i = 0; i < 1000; ++i) world.createBody(testing::ball(Vec3::Zero()));
  ASSERT_NO_THROW(world.step(1.0 / 60.0));
  EXPECT_TRUE(world.warnings().pairsLimited);
  // A thousand colliders are under the budgets' floors, which are then the budgets.
  EXPECT_LE(world.collisionWorld().candidatePairs().size(), collision::kMinPairBudget);
  EXPECT_LE(world.contacts().size(), collision::kMinManifoldBudget);
  for (const BodyId id : world.bodyIds()) {
    ASSERT_TRUE(world.body(id).position().allFinite());
  }
}

TEST(StepLimits, ABodyThatLeavesTheWorldIsBlamedForLeaving) {
  WorldSettings settings;
  World world(settings);
  BodyDef def = testing::ball(Vec3(0.0, -kMaxCoordinate + 1.0, 0.0));
  def.name = "faller";
  def.linearVelocity = Vec3(0.0, -120.0, 0.0);
  world.createBody(def);
  const std::uint64_t before = stateHash(world);
  EXPECT_TRUE(throwsErrorMentioning([&] { world.step(1.0 / 60.0); },
                                    {"faller", "beyond the world's bounds", "left the world"}));
  EXPECT_EQ(stateHash(world), before);
}

}  // namespace
}  // namespace tumble
