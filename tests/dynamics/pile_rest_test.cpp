// Seeded random piles of spheres, boxes and cones poured into an open bin: with sleeping on the
// whole pile must fall asleep, and with it off come to rest.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

constexpr double kDt = 1.0 / 60.0;
constexpr int kBodies = 100;
constexpr double kResistance = 0.003;  // m of rolling resistance and spinning friction

void addWall(World& world, const Vec3& halfExtents, const Vec3& position) {
  world.createBody(testing::staticBox(halfExtents, position));
}

// A 4 m square bin, open at the top, and bodies of 0.12 to 0.22 m, 200 to 1000 kg/m^3 and
// friction 0.4 to 0.8 dropped into it in six layers, from a fixed linear congruential sequence.
std::vector<BodyId> pourPile(World& world, unsigned seed) {
  const double halfWidth = 2.0, height = 3.0, wall = 0.25;
  addWall(world, Vec3(halfWidth + 2 * wall, wall, halfWidth + 2 * wall), Vec3(0.0, -wall, 0.0));
  for (const double side : {-1.0, 1.0}) {
    addWall(world, Vec3(wall, height / 2, halfWidth + 2 * wall),
            Vec3(side * (halfWidth + wall), height / 2, 0.0));
    addWall(world, Vec3(halfWidth, height / 2, wall),
            Vec3(0.0, height / 2, side * (halfWidth + wall)));
  }
  auto uniform = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<double>(seed >> 8) / static_cast<double>(1u << 24);
  };
  std::vector<BodyId> ids;
  for (int i = 0; i < kBodies; ++i) {
    BodyDef def;
    const double size = 0.12 + 0.1 * uniform();
    switch (static_cast<int>(3 * uniform())) {
      case 0: def.shape = collision::Sphere{size}; break;
      case 1: def.shape = collision::Box{Vec3(size, size * (0.6 + 0.8 * uniform()), size)}; break;
      default: def.shape = collision::Cone{size, 2.0 * size}; break;
    }
    def.position =
        Vec3(-1.5 + 0.5 * (i % 6) + 0.05 * uniform(), 0.4 + 0.6 * (i / 36) + 0.1 * uniform(),
             -1.5 + 0.5 * ((i / 6) % 6) + 0.05 * uniform());
    const Vec3 axis = Vec3(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5).normalized();
    def.orientation = Quat(Eigen::AngleAxisd(6.28 * uniform(), axis));
    def.linearVelocity = Vec3(uniform() - 0.5, 0.0, uniform() - 0.5);
    def.density = 200.0 + 800.0 * uniform();
    def.restitution = 0.0;
    def.friction = 0.4 + 0.4 * uniform();
    def.rollingResistance = kResistance;
    def.spinningFriction = kResistance;
    def.name = "body-" + std::to_string(i);
    ids.push_back(world.createBody(def));
  }
  return ids;
}

class PileRest : public ::testing::TestWithParam<unsigned> {};

// Measured: every body asleep by 5.2, 6.6 and 3.9 s on seeds 1, 2 and 3, and by 6.3 s on nine
// more seeds tried (docs/solver.md).
TEST_P(PileRest, WithSleepingEveryBodyIsAsleepWithinTenSeconds) {
  WorldSettings settings;
  settings.sleeping = true;
  World world(settings);
  const std::vector<BodyId> ids = pourPile(world, GetParam());
  for (int step = 1; step <= 10 * 60; ++step) world.step(kDt);
  for (const BodyId id : ids) EXPECT_TRUE(world.body(id).isAsleep()) << world.body(id).name();
}

// With sleeping off, the pile's friction must hold it: a sticking contact's drift is pulled back
// (docs/solver.md, section 2d). A body is at rest when over the last 10 s of 30 it moves no faster
// than 2 mm/s and turns no faster than 0.01 rad/s. Which bodies end up rocking is chaotic: on 144
// piles (12 seeds, each poured 12 times with every start nudged by 0 to 11 nm) 74% came wholly to
// rest and the others left 1 to 21 of their 100 bodies moving. So the test pours eight piles and
// asks what held on each of the twelve pours of these eight seeds (at most 21 bodies moving in a
// pile, 29 in all eight): at least 75 bodies at rest in every pile, and at most 5% of all 800
// moving.
TEST(PileRestAwake, MostBodiesComeToRestOverTheLastTenOfThirtySeconds) {
  const unsigned piles = 8;
  long movingInAll = 0;
  for (unsigned seed = 1; seed <= piles; ++seed) {
    World world;
    const std::vector<BodyId> ids = pourPile(world, seed);
    std::vector<bool> moving(ids.size(), false);
    for (int step = 1; step <= 30 * 60; ++step) {
      world.step(kDt);
      if (step <= 20 * 60) continue;
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const Body& b = world.body(ids[i]);
        if (b.linearVelocity().norm() >= 2e-3 || b.angularVelocity().norm() >= 0.01) {
          moving[i] = true;
        }
      }
    }
    const long count = std::count(moving.begin(), moving.end(), true);
    EXPECT_LE(count, 25) << "seed " << seed;
    movingInAll += count;
  }
  EXPECT_LE(movingInAll, static_cast<long>(piles * kBodies / 20));
}

INSTANTIATE_TEST_SUITE_P(Seeds, PileRest, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace tumble
