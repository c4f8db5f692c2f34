// The panel's energy plot: what it records must be the world's energies, so that a plot that
// climbs means a world that gains energy.

#include <gtest/gtest.h>

#include "energy_history.h"
#include "tumble/world.h"

namespace tumble::viewer {
namespace {

TEST(EnergyHistory, AFallingBodyTradesPotentialForKineticEnergy) {
  World world;
  BodyDef ball;
  ball.shape = collision::Sphere{0.5};
  ball.mass = 2.0;
  ball.position = Vec3(0.3, 100.0, -0.2);
  world.createBody(ball);
  EnergyHistory energy;
  energy.record(world);
  for (int i = 0; i < 60; ++i) {
    world.step(1.0 / 60.0);
    energy.record(world);
  }
  ASSERT_EQ(energy.kinetic().size(), 61u);
  EXPECT_EQ(energy.potential().front(), 0.0f);  // measured from the first record
  const double drop = 100.0 - world.body(world.bodyIds().front()).position().y();
  EXPECT_FLOAT_EQ(-energy.potential().back(), static_cast<float>(2.0 * 9.81 * drop));
  EXPECT_FLOAT_EQ(energy.kinetic().back(), static_cast<float>(world.kineticEnergy()));
  // Free fall trades one for the other: the 96 J gained match the potential lost to within the
  // substepped integration's first-order drift, g t dt / 2n of height (0.2%).
  EXPECT_NEAR(energy.kinetic().back() + energy.potential().back(), 0.0,
              3e-3 * energy.kinetic().back());
}

TEST(EnergyHistory, KeepsOnlyTheLastStepsAndStartsAgainWhenCleared) {
  World world;
  BodyDef ball;
  ball.shape = collision::Sphere{0.5};
  ball.position = Vec3(0.0, 1000.0, 0.0);
  world.createBody(ball);
  EnergyHistory energy;
  for (std::size_t i = 0; i < EnergyHistory::kSteps + 50; ++i) {
    world.step(1.0 / 60.0);
    energy.record(world);
  }
  EXPECT_EQ(energy.kinetic().size(), EnergyHistory::kSteps);
  EXPECT_EQ(energy.potential().size(), EnergyHistory::kSteps);
  EXPECT_FLOAT_EQ(energy.kinetic().back(), static_cast<float>(world.kineticEnergy()));
  energy.clear();
  energy.record(world);
  EXPECT_EQ(energy.kinetic().size(), 1u);
  EXPECT_EQ(energy.potential().back(), 0.0f);
}

TEST(EnergyHistory, PotentialEnergyFollowsGravityScaleAndSkipsStaticBodies) {
  World world;
  BodyDef light;
  light.shape = collision::Sphere{0.5};
  light.mass = 3.0;
  light.gravityScale = 0.5;
  light.position = Vec3(0.0, 2.0, 0.0);
  world.createBody(light);
  BodyDef wall = light;
  wall.type = BodyType::Static;
  wall.position = Vec3(5.0, 40.0, 0.0);
  world.createBody(wall);
  EXPECT_DOUBLE_EQ(potentialEnergy(world), 3.0 * 0.5 * 9.81 * 2.0);
}

}  // namespace
}  // namespace tumble::viewer
