// Resting stacks at dt = 1/60 with sleeping off, against the answer that nothing should move.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::cube;
using testing::groundSlab;

constexpr double kDt = 1.0 / 60.0;

// The largest distance any body got from its start over `seconds`.
double maxDrift(World& world, const std::vector<BodyId>& ids, double seconds) {
  std::vector<Vec3> start;
  for (const BodyId id : ids) start.push_back(world.body(id).position());
  double drift = 0.0;
  for (int s = 0; s < static_cast<int>(std::lround(seconds / kDt)); ++s) {
    world.step(kDt);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      drift = std::max(drift, (world.body(ids[i]).position() - start[i]).norm());
    }
  }
  return drift;
}

// A pyramid of unit cubes, `base` in its lowest row, on the ground, exactly touching.
std::vector<BodyId> pyramid(World& world, int base) {
  world.createBody(groundSlab());
  std::vector<BodyId> ids;
  for (int row = 0; row < base; ++row) {
    for (int i = 0; i < base - row; ++i) {
      ids.push_back(world.createBody(cube(Vec3(-0.5 * (base - 1 - row) + i, 0.5 + row, 0.0))));
    }
  }
  return ids;
}

TEST(Stacking, PyramidOfFiftyFiveCubesStands) {
  World world;
  const std::vector<BodyId> ids = pyramid(world, 10);
  // 1.29 mm measured; 2.05 mm with springs that ignore their load.
  EXPECT_LT(maxDrift(world, ids, 20.0), 0.0016);
}

// Each cube rests half on each of two below it, and the top one sinks by the compressions of
// every layer under it, each loaded more than the one above.
TEST(Stacking, PyramidOfOneHundredTwentyCubesStands) {
  World world;
  const std::vector<BodyId> ids = pyramid(world, 15);
  const double topHeight = world.body(ids.back()).position().y();
  // 2.7 mm measured, most of it the first half second, while the contacts first take the load.
  EXPECT_LT(maxDrift(world, ids, 20.0), 0.006);
  // 2.40 mm measured; 4.47 mm with springs that ignore their load.
  EXPECT_LT(topHeight - world.body(ids.back()).position().y(), 0.0032);
}

// Soft contacts settle where the spring carries the load: a contact carrying the weight W of the
// bodies above it is compressed W / (m_s omega^2), the spring mass m_s being the pair's
// effective mass m, between two moving bodies stiffened for the load up to 2 m. At the default
// 60 Hz (120 Hz against the floor) the ten-cube tower settles 3.3 mm and the 100 kg cube on a
// 1 kg one 5.2 mm, against 6.4 and 8.7 mm with springs of mass m, with 1 iteration per substep
// (docs/solver.md).
TEST(Stacking, TowerOfTenCubesStands) {
  World world;
  world.createBody(groundSlab());
  std::vector<BodyId> ids;
  for (int i = 0; i < 10; ++i) ids.push_back(world.createBody(cube(Vec3(0.0, 0.5 + i, 0.0))));
  EXPECT_LT(maxDrift(world, ids, 20.0), 0.0045);
}

TEST(Stacking, HeavyCubeOnALightOneSinksLessThanSixMillimetres) {
  World world;
  world.createBody(groundSlab());
  world.createBody(cube(Vec3(0.0, 0.5, 0.0), 0.5, 1.0));
  const BodyId heavy = world.createBody(cube(Vec3(0.0, 1.5, 0.0), 0.5, 100.0));
  EXPECT_LT(maxDrift(world, {heavy}, 20.0), 0.006);
}

// A light body carrying a heavy one must come to rest once disturbed. With the floor's rows
// stiffened for their load too, the 1 kg cube, set turning at 0.5 rad/s, kept the pair rocking
// at 0.25 rad/s for ever; now it is down to 3e-5 rad/s by 30 s, and 4e-4 rad/s at 20 s.
TEST(Stacking, LightCubeUnderAHeavyOneComesToRestOnceTurned) {
  World world;
  world.createBody(groundSlab());
  BodyDef light = cube(Vec3(0.0, 0.5, 0.0), 0.5, 1.0);
  light.angularVelocity = Vec3(0.5, 0.0, 0.15);
  const BodyId lightId = world.createBody(light);
  const BodyId heavyId = world.createBody(cube(Vec3(0.0, 1.5, 0.0), 0.5, 100.0));
  double fastest = 0.0;  // the fastest turn rate of either over the last second of 30
  for (int s = 1; s <= 1800; ++s) {
    world.step(kDt);
    if (s <= 1740) continue;
    fastest = std::max({fastest, world.body(lightId).angularVelocity().norm(),
                        world.body(heavyId).angularVelocity().norm()});
  }
  EXPECT_LT(fastest, 1e-3);
}

// The sag goes as 1 / omega^2, and the frequency may rise with the substep rate (it is capped at
// an eighth of it, docs/solver.md section 2b): sixteen substeps at 120 Hz hold every stack to a
// millimetre, at about 1.7 times the default's cost (docs/benchmarks.md, preset `stiff`).
WorldSettings stiffContacts() {
  WorldSettings settings;
  settings.substeps = 16;
  settings.contactHertz = 120.0;
  return settings;
}

TEST(Stacking, StiffContactsHoldTheTowerOfTenToAMillimetre) {
  World world(stiffContacts());
  world.createBody(groundSlab());
  std::vector<BodyId> ids;
  for (int i = 0; i < 10; ++i) ids.push_back(world.createBody(cube(Vec3(0.0, 0.5 + i, 0.0))));
  const double topHeight = world.body(ids.back()).position().y();
  // 0.82 mm measured, the top's drop; 3.26 mm at the defaults.
  EXPECT_LT(maxDrift(world, ids, 20.0), 1e-3);
  EXPECT_LT(topHeight - world.body(ids.back()).position().y(), 1e-3);
}

TEST(Stacking, StiffContactsHoldTheHeavyCubeOnALightOneToTwoMillimetres) {
  World world(stiffContacts());
  world.createBody(groundSlab());
  world.createBody(cube(Vec3(0.0, 0.5, 0.0), 0.5, 1.0));
  const BodyId heavy = world.createBody(cube(Vec3(0.0, 1.5, 0.0), 0.5, 100.0));
  // 1.31 mm measured; 5.23 mm at the defaults.
  EXPECT_LT(maxDrift(world, {heavy}, 20.0), 2e-3);
}

TEST(Stacking, StiffContactsHoldThePyramidOfTwoHundredTenCubesToThreeMillimetres) {
  World world(stiffContacts());
  const std::vector<BodyId> ids = pyramid(world, 20);
  // 1.15 mm measured, the largest drift of any cube; 6.16 mm at the defaults.
  EXPECT_LT(maxDrift(world, ids, 20.0), 3e-3);
}

TEST(Stacking, ConeOnItsBaseStaysUpright) {
  World world;
  world.createBody(groundSlab());
  BodyDef def;
  def.shape = collision::Cone{0.5, 1.0};
  def.position = Vec3(0.0, 0.25, 0.0);  // centroid h/4 above the base
  const BodyId cone = world.createBody(def);
  double tilt = 0.0;
  for (int s = 0; s < 1200; ++s) {
    world.step(kDt);
    const double up = (world.body(cone).orientation() * Vec3::UnitY()).y();
    tilt = std::max(tilt, std::acos(std::min(1.0, up)));
  }
  EXPECT_LT(tilt * 180.0 / std::numbers::pi, 0.5);
  EXPECT_NEAR(world.body(cone).position().y(), 0.25, 0.005);  // resting on the floor, not in it
}

}  // namespace
}  // namespace tumble
