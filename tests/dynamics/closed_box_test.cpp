// A hundred mixed shapes dropped into a closed box with restitution 0: the pile must settle,
// never feed energy back into itself once settled, and end at rest.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr double kHalfWidth = 3.0, kHeight = 6.0, kWall = 0.5;  // m, inside half width and height

void addWall(World& world, const Vec3& halfExtents, const Vec3& position) {
  world.createBody(testing::staticBox(halfExtents, position));
}

std::vector<BodyId> dropMixedShapes(World& world) {
  const double outer = kHalfWidth + 2.0 * kWall;
  addWall(world, Vec3(outer, kWall, outer), Vec3(0.0, -kWall, 0.0));
  addWall(world, Vec3(outer, kWall, outer), Vec3(0.0, kHeight + kWall, 0.0));
  for (const double side : {-1.0, 1.0}) {
    addWall(world, Vec3(kWall, kHeight / 2, outer),
            Vec3(side * (kHalfWidth + kWall), kHeight / 2, 0.0));
    addWall(world, Vec3(kHalfWidth, kHeight / 2, kWall),
            Vec3(0.0, kHeight / 2, side * (kHalfWidth + kWall)));
  }
  // A fixed linear congruential sequence: the same pile on every run and platform.
  unsigned seed = 12345;
  auto uniform = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<double>(seed >> 8) / static_cast<double>(1u << 24);
  };
  std::vector<BodyId> ids;
  for (int i = 0; i < 100; ++i) {
    BodyDef def;
    const double size = 0.2 + 0.15 * uniform();
    switch (i % 3) {
      case 0: def.shape = collision::Sphere{size}; break;
      case 1: def.shape = collision::Box{Vec3(size, size * (0.6 + 0.8 * uniform()), size)}; break;
      default: def.shape = collision::Cone{size, 2.0 * size}; break;
    }
    def.name = "body-" + std::to_string(i);
    def.position = Vec3(-2.0 + i % 5, 0.5 + 1.2 * (i / 25) + 0.1 * uniform(), -2.0 + (i / 5) % 5);
    const Vec3 axis = Vec3(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5).normalized();
    def.orientation = Quat(Eigen::AngleAxisd(6.28 * uniform(), axis));
    def.linearVelocity = Vec3(uniform() - 0.5, 0.0, uniform() - 0.5);
    def.density = 500.0;
    def.restitution = 0.0;
    // Without these, spheres roll and spin on a flat floor for ever and nothing ends at rest.
    def.rollingResistance = 0.005;
    def.spinningFriction = 0.005;
    ids.push_back(world.createBody(def));
  }
  return ids;
}

TEST(ClosedBox, APileOfMixedShapesSettlesWithoutGainingEnergyAndEndsAtRest) {
  WorldSettings settings;
  settings.sleeping = true;  // "at rest" is a sleeping pile; the stacking tests run without it
  World world(settings);
  const std::vector<BodyId> ids = dropMixedShapes(world);

  auto potential = [&] {
    double total = 0.0;
    for (const BodyId id : ids)
      total -= world.body(id).mass() * settings.gravity.dot(world.body(id).position());
    return total;
  };
  const double potentialAtStart = potential();
  double previous = world.kineticEnergy();
  double settledAt = -1.0, largestGain = 0.0;
  int quietSteps = 0;
  for (int step = 1; step <= 12 * 60; ++step) {
    world.step(kDt);
    const double energy = world.kineticEnergy();
    // Quiet for half a second: a body balanced on an edge may still tip over just after the
    // first quiet step, which turns height into motion and is settling, not a gain.
    quietSteps = energy < 1e-3 ? quietSteps + 1 : 0;
    if (settledAt < 0.0 && quietSteps >= 30) {
      settledAt = step * kDt;
    } else if (settledAt >= 0.0) {
      largestGain = std::max(largestGain, energy - previous);
    }
    previous = energy;
  }
  ASSERT_GT(settledAt, 0.0) << "the pile never settled below 1 mJ";
  // Settled is kinetic energy under 1 mJ, less than a millionth of what the drop released.
  // From then on the islands still awake may trade micro-joules with their contacts as they come
  // to rest (9.6 uJ measured); 0.1 mJ would be a body knocked loose.
  EXPECT_LT(1e-3, 1e-6 * (potentialAtStart - potential()));
  EXPECT_LT(largestGain, 1e-4);
  EXPECT_EQ(world.kineticEnergy(), 0.0);
  for (const BodyId id : ids) {
    const Body& b = world.body(id);
    EXPECT_TRUE(b.isAsleep()) << b.name();
    EXPECT_GT(b.position().y(), 0.0) << b.name();
    EXPECT_LT(b.position().cwiseAbs().x(), kHalfWidth) << b.name();
    EXPECT_LT(b.position().cwiseAbs().z(), kHalfWidth) << b.name();
  }
}

}  // namespace
}  // namespace tumble
