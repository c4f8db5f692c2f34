// Restitution: bounce heights, Newton's cradle, and fast bodies against thin walls.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::ball;
using testing::groundSlab;

constexpr double kDt = 1.0 / 60.0;
constexpr double kG = 9.81;

struct Bounce {
  double fellFrom;  // m: height of the ball's energy just before it touched
  double rebound;   // m: height of its energy just after it left
};

// Heights are energy heights y + v^2 / 2g of the ball's bottom, read just before and just after
// each bounce. Restitution scales the normal speed by e, so the height by e^2, exactly. Reading
// energy rather than the discrete apex keeps the integrator's separate, known flight error out:
// semi-implicit Euler lets a ball lose h |v| of height over each fall and rise (h the substep,
// 0.9 cm for a 1 m drop at 60 Hz with 8 substeps; see docs/solver.md).
std::vector<Bounce> drop(double restitution, int bounces) {
  World world;
  world.createBody(groundSlab(0.5, restitution));
  BodyDef def = ball(Vec3(0.0, 1.5, 0.0));  // bottom 1 m above the ground
  def.restitution = restitution;
  const BodyId id = world.createBody(def);
  std::vector<Bounce> out;
  double before = 1.0;
  bool rising = false;
  for (int s = 0; s < 100000 && static_cast<int>(out.size()) < bounces; ++s) {
    world.step(kDt);
    const Body& b = world.body(id);
    const double y = b.position().y() - 0.5, v = b.linearVelocity().y();
    const double energyHeight = y + v * v / (2.0 * kG);
    if (v < 0.0) before = energyHeight;
    if (v > 0.0 && !rising) out.push_back({before, energyHeight});
    rising = v > 0.0;
  }
  return out;
}

TEST(Bounce, ReboundsToESquaredOfTheDropForThreeBounces) {
  for (double e : {0.5, 0.8}) {
    const std::vector<Bounce> bounces = drop(e, 3);
    ASSERT_EQ(bounces.size(), 3u) << "e = " << e;
    EXPECT_NEAR(bounces[0].fellFrom, 1.0, 0.02);
    for (const Bounce& b : bounces) {
      EXPECT_NEAR(b.rebound / b.fellFrom, e * e, 0.02 * e * e) << "e = " << e;
    }
  }
}

TEST(Bounce, PerfectlyElasticBallNeverRisesAboveItsStart) {
  // Every bounce gives back exactly the energy it met (e^2 = 1 to 0.2%), and nothing may add any:
  // over 100 bounces the ball's energy height never exceeds the 1 m it started from. (It slowly
  // falls, by the flight error above, about 0.9% a bounce.)
  const std::vector<Bounce> bounces = drop(1.0, 100);
  ASSERT_GE(bounces.size(), 60u);  // it stops bouncing only once impacts fall below 1 m/s
  for (std::size_t i = 0; i < bounces.size(); ++i) {
    EXPECT_LE(bounces[i].rebound, 1.0) << "bounce " << i;
    // Energy read at step ends wobbles by about h |v| / 2 over the height, 0.5% of a 1 m drop
    // but more for the low late bounces: the ratio is checked while the ball is still high.
    if (i < 10) {
      EXPECT_NEAR(bounces[i].rebound / bounces[i].fellFrom, 1.0, 0.02) << "bounce " << i;
    }
  }
}

// Five equal 1 kg balls in a row without gravity or friction, e = 1; the first `ballsIn`
// touch each other and arrive together at 2 m/s (above the 1 m/s threshold below which nothing
// bounces). Returns every ball's x velocity after 2 s.
std::vector<double> cradleVelocities(int ballsIn) {
  WorldSettings settings;
  settings.gravity.setZero();
  World world(settings);
  std::vector<BodyId> ids;
  for (int i = 0; i < 5; ++i) {
    BodyDef def = ball(Vec3(i * 1.0, 0.0, 0.0));
    def.restitution = 1.0;
    def.friction = 0.0;
    if (i < ballsIn) {
      def.position.x() -= 0.5;
      def.linearVelocity = Vec3(2.0, 0.0, 0.0);
    }
    ids.push_back(world.createBody(def));
  }
  for (int s = 0; s < 120; ++s) world.step(kDt);
  std::vector<double> velocities;
  for (const BodyId id : ids) velocities.push_back(world.body(id).linearVelocity().x());
  return velocities;
}

TEST(Bounce, NewtonsCradleSendsOneBallOut) {
  // Sequential pairwise impacts pass the momentum down the row.
  const std::vector<double> v = cradleVelocities(1);
  EXPECT_NEAR(v[4], 2.0, 1e-9);
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(v[i]), 1e-9);
}

TEST(Bounce, NewtonsCradleSendsTwoBallsOutForTwoIn) {
  // The front ball of the pair meets the row first and passes its momentum down it; the rear
  // ball then meets the front one, now at rest, and passes its own down to the last but one.
  // Each is a two-body impact between equal masses, which swaps their velocities: the last two
  // leave at 2 m/s and the rest stop.
  const std::vector<double> v = cradleVelocities(2);
  EXPECT_NEAR(v[3], 2.0, 1e-9);
  EXPECT_NEAR(v[4], 2.0, 1e-9);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(v[i]), 1e-9);
  EXPECT_NEAR(v[0] + v[1] + v[2] + v[3] + v[4], 4.0, 1e-9);  // 1 kg each
}

TEST(Bounce, FastSmallSphereNeverTunnelsThroughAThinSlab) {
  // r = 0.1 m at 20 m/s moves 0.33 m a step, more than the slab (0.1 m) and the sphere together.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> offset(-0.5, 0.5), phase(0.0, 0.33);
  int passedThrough = 0;
  for (int trial = 0; trial < 100; ++trial) {
    WorldSettings settings;
    settings.gravity.setZero();
    World world(settings);
    BodyDef slab;
    slab.type = BodyType::Static;
    slab.shape = collision::Box{Vec3(2.0, 0.05, 2.0)};
    world.createBody(slab);
    BodyDef def = ball(Vec3(offset(random), 1.0 + phase(random), offset(random)), 0.1);
    def.linearVelocity = Vec3(0.0, -20.0, 0.0);
    const BodyId id = world.createBody(def);
    for (int s = 0; s < 30; ++s) world.step(kDt);
    if (world.body(id).position().y() < 0.0) ++passedThrough;
  }
  EXPECT_EQ(passedThrough, 0);
}

}  // namespace
}  // namespace tumble
