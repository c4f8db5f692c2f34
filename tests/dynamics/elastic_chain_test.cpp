// Impacts against the two-body collision law, in rows of balls (Newton's cradle, with and without
// gaps) and off centre on a free box: momentum is exact, perfectly elastic impacts keep every
// joule, and no impact with e <= 1 ever adds energy.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::ball;
using testing::groundSlab;

constexpr double kRadius = 0.3;  // m
constexpr double kMass = 2.0;    // kg
constexpr double kSpeed = 2.0;   // m/s, of the incoming balls

struct Chain {
  int balls;     // in the row, the incoming ones included
  int incoming;  // the first `incoming` balls arrive at kSpeed
  double gap;    // m, between neighbours (the incoming ones start 10 cm before the rest)
  double dt;     // s
  double restitution;
  bool onFloor;  // resting on a frictionless floor under gravity, or floating without gravity
  std::string describe() const {
    std::ostringstream out;
    out << balls << " balls, " << incoming << " in, gap " << gap * 1000.0 << " mm, dt 1/"
        << std::lround(1.0 / dt) << ", e " << restitution
        << (onFloor ? ", on a floor" : ", floating");
    return out.str();
  }
};

struct ChainRun {
  std::vector<double> velocities;        // m/s along the row, at the end
  double energyBefore, energyAfter;      // J, kinetic, of the balls
  double momentumBefore, momentumAfter;  // kg m/s along the row
  double largestStepGain = 0.0;          // J, the most kinetic energy any step added
  double largestCrossSpeed = 0.0;        // m/s, across the row, at any step end
};

double ballsEnergy(const World& world, const std::vector<BodyId>& ids) {
  double total = 0.0;
  for (const BodyId id : ids) {
    const Body& b = world.body(id);
    total += 0.5 * b.mass() * b.linearVelocity().squaredNorm() +
             0.5 * b.angularVelocity().dot(b.inertiaWorld() * b.angularVelocity());
  }
  return total;
}

ChainRun runChain(const Chain& c) {
  WorldSettings settings;
  if (!c.onFloor) settings.gravity.setZero();
  World world(settings);
  if (c.onFloor) world.createBody(groundSlab(0.0));
  std::vector<BodyId> ids;
  double x = 0.0;
  for (int i = 0; i < c.balls; ++i) {
    BodyDef def = ball(Vec3(x, c.onFloor ? kRadius : 0.0, 0.0), kRadius, kMass);
    def.restitution = c.restitution;
    def.friction = 0.0;
    if (i < c.incoming) def.linearVelocity = Vec3(kSpeed, 0.0, 0.0);
    ids.push_back(world.createBody(def));
    x += 2.0 * kRadius + c.gap + (i == c.incoming - 1 ? 0.1 : 0.0);
  }
  ChainRun run;
  run.energyBefore = ballsEnergy(world, ids);
  run.momentumBefore = world.linearMomentum().x();
  double energy = run.energyBefore;
  // Long enough for every impact and for the last ball to be well clear of the row.
  for (int s = 0; s < static_cast<int>(std::lround(1.5 / c.dt)); ++s) {
    world.step(c.dt);
    const double now = ballsEnergy(world, ids);
    run.largestStepGain = std::max(run.largestStepGain, now - energy);
    energy = now;
    for (const BodyId id : ids) {
      const Vec3 v = world.body(id).linearVelocity();
      run.largestCrossSpeed =
          std::max(run.largestCrossSpeed, c.onFloor ? std::abs(v.z()) : std::hypot(v.y(), v.z()));
    }
  }
  run.energyAfter = energy;
  run.momentumAfter = world.linearMomentum().x();
  for (const BodyId id : ids) run.velocities.push_back(world.body(id).linearVelocity().x());
  return run;
}

std::string listed(const std::vector<double>& v) {
  std::ostringstream out;
  for (double x : v) out << x << " ";
  return out.str();
}

TEST(ElasticChain, FiveBallsWithGapsSendTheLastOneOutAtTheIncomingSpeed) {
  // The row that lost 22% to 58% of its energy when impacts inside a step were left to the
  // inelastic contact solver (at dt = 1/240 three balls left at 0.42, 0.42 and 1.16 m/s).
  for (double dt : {1.0 / 60.0, 1.0 / 240.0}) {
    const Chain c{5, 1, 0.005, dt, 1.0, false};
    const ChainRun run = runChain(c);
    EXPECT_NEAR(run.velocities[4], kSpeed, 1e-6) << c.describe() << ": " << listed(run.velocities);
    for (int i = 0; i < 4; ++i) {
      EXPECT_LT(std::abs(run.velocities[i]), 1e-6)
          << c.describe() << ": " << listed(run.velocities);
    }
    EXPECT_NEAR(run.energyAfter / run.energyBefore, 1.0, 1e-9) << c.describe();
  }
}

TEST(ElasticChain, ElasticRowsKeepMomentumAndEnergyAndWithGapsEndAsTwoBodyImpactsSay) {
  // With gaps every impact is a separate two-body collision between equal masses, which swaps
  // their velocities: the last `incoming` balls leave at the incoming speed and the rest stop.
  // Touching balls meet several at once, which two-body impacts resolve in some order: there
  // only the conservation laws are claimed.
  for (int balls = 2; balls <= 6; ++balls) {
    for (int incoming = 1; incoming <= 2 && incoming < balls; ++incoming) {
      for (double gap : {0.0, 0.005, 0.02}) {
        for (double dt : {1.0 / 30.0, 1.0 / 60.0, 1.0 / 120.0, 1.0 / 240.0}) {
          const Chain c{balls, incoming, gap, dt, 1.0, false};
          const ChainRun run = runChain(c);
          EXPECT_NEAR(run.momentumAfter, run.momentumBefore, 1e-12 * run.momentumBefore)
              << c.describe();
          EXPECT_NEAR(run.energyAfter / run.energyBefore, 1.0, 1e-9) << c.describe();
          EXPECT_LT(run.largestCrossSpeed, 1e-12) << c.describe();
          if (gap == 0.0 && incoming > 1) continue;
          for (int i = 0; i < balls; ++i) {
            const double expected = i >= balls - incoming ? kSpeed : 0.0;
            EXPECT_NEAR(run.velocities[i], expected, 1e-6)
                << c.describe() << ", ball " << i << ": " << listed(run.velocities);
          }
        }
      }
    }
  }
}

TEST(ElasticChain, ARowOnAFrictionlessFloorBehavesAsAFloatingOne) {
  // Gravity across the row: the floor carries the weight, and the impacts along the row are
  // those of the floating row. The floor's soft contacts keep a vertical jitter far below the
  // tolerance on the energy along the row.
  for (double dt : {1.0 / 60.0, 1.0 / 240.0}) {
    for (double gap : {0.0, 0.005}) {
      const Chain c{5, 1, gap, dt, 1.0, true};
      const ChainRun run = runChain(c);
      EXPECT_NEAR(run.momentumAfter, run.momentumBefore, 1e-12 * run.momentumBefore)
          << c.describe();
      EXPECT_NEAR(run.velocities[4], kSpeed, 1e-6)
          << c.describe() << ": " << listed(run.velocities);
      for (int i = 0; i < 4; ++i) {
        EXPECT_LT(std::abs(run.velocities[i]), 1e-6)
            << c.describe() << ": " << listed(run.velocities);
      }
      double alongRow = 0.0;
      for (double v : run.velocities) alongRow += 0.5 * kMass * v * v;
      EXPECT_NEAR(alongRow / run.energyBefore, 1.0, 1e-9) << c.describe();
    }
  }
}

TEST(ElasticChain, NoImpactAddsEnergyWhateverTheRestitution) {
  // An impact leaves at e times the speed it met (e <= 1), which can only take energy away. A
  // step may still hand back a little: below the restitution threshold touching balls are held
  // by soft contacts, springs that give back what they stored while compressed, m (omega d)^2 / 2
  // for an overlap d (at 60 Hz and d = 10 um, 1e-6 J). Measured: at most 3e-7 of the row's
  // energy in one step (e = 0.3, touching, 1/240 s), never more over the whole run.
  for (double e : {0.0, 0.3, 0.7, 1.0}) {
    for (double gap : {0.0, 0.005, 0.02}) {
      for (double dt : {1.0 / 30.0, 1.0 / 60.0, 1.0 / 240.0}) {
        const Chain c{5, 2, gap, dt, e, false};
        const ChainRun run = runChain(c);
        EXPECT_NEAR(run.momentumAfter, run.momentumBefore, 1e-12 * run.momentumBefore)
            << c.describe();
        EXPECT_LE(run.largestStepGain, 1e-6 * run.energyBefore) << c.describe();
        EXPECT_LE(run.energyAfter, run.energyBefore * (1.0 + 1e-12)) << c.describe();
      }
    }
  }
}

// A ball meets a free box at rest off centre, without gravity, and the box spins away.
struct OffCentreImpact {
  double restitution, friction, dt;
  Vec3 offset;  // m, of the ball's path from the box's centre, across the face it hits
  std::string describe() const {
    std::ostringstream out;
    out << "e " << restitution << ", mu " << friction << ", dt 1/" << std::lround(1.0 / dt)
        << ", offset " << offset.transpose();
    return out.str();
  }
};

TEST(ElasticChain, AnOffCentreImpactOnABoxAddsNoEnergyAndFollowsTheImpulseLaw) {
  const Vec3 halfExtents(0.5, 0.25, 0.4);
  const double boxMass = 3.0, ballMass = 1.0, speed = 3.0;
  for (double e : {0.0, 0.3, 0.7, 1.0}) {
    for (double friction : {0.0, 0.5}) {
      for (double dt : {1.0 / 60.0, 1.0 / 240.0}) {
        for (const Vec3& offset : {Vec3(0.0, 0.2, 0.1), Vec3(0.0, -0.15, 0.3)}) {
          const OffCentreImpact c{e, friction, dt, offset};
          WorldSettings settings;
          settings.gravity.setZero();
          World world(settings);
          BodyDef boxDef;
          boxDef.shape = collision::Box{halfExtents};
          boxDef.mass = boxMass;
          boxDef.restitution = e;
          boxDef.friction = friction;
          const BodyId box = world.createBody(boxDef);
          BodyDef ballDef = ball(Vec3(1.2, 0.0, 0.0) + offset, kRadius, ballMass);
          ballDef.linearVelocity = Vec3(-speed, 0.0, 0.0);
          ballDef.restitution = e;
          ballDef.friction = friction;
          const BodyId b = world.createBody(ballDef);
          // Along the face normal, at the lever r from the box's centre to the contact:
          // k = 1/m_ball + 1/m_box + (r x n) . I^-1 (r x n), j = (1 + e) v / k. A head-on
          // ball and a face normal leave friction nothing to do: the slip across the face
          // starts at zero, and the ball's spin can take none.
          const Vec3 n(1.0, 0.0, 0.0);
          const Vec3 arm = Vec3(halfExtents.x(), offset.y(), offset.z()).cross(n);
          const double k =
              1.0 / ballMass + 1.0 / boxMass + arm.dot(world.body(box).inverseInertiaWorld() * arm);
          const double j = (1.0 + e) * speed / k;
          const double energyBefore = world.kineticEnergy();
          const Vec3 momentumBefore = world.linearMomentum();
          double energy = energyBefore, largestGain = 0.0;
          bool checkedImpact = false;
          for (int s = 0; s < static_cast<int>(std::lround(1.0 / dt)); ++s) {
            world.step(dt);
            largestGain = std::max(largestGain, world.kineticEnergy() - energy);
            energy = world.kineticEnergy();
            if (!checkedImpact && world.body(b).linearVelocity().x() != -speed) {
              // The step of the impact; afterwards the spinning box may meet the ball again.
              checkedImpact = true;
              EXPECT_NEAR(world.body(b).linearVelocity().x(), -speed + j / ballMass, 1e-9)
                  << c.describe();
              EXPECT_NEAR(world.body(box).linearVelocity().x(), -j / boxMass, 1e-9) << c.describe();
              const double kept = world.kineticEnergy() / energyBefore;
              // Within the impact's step the spinning box wobbles by a few 1e-12 (see below).
              if (e == 1.0) {
                EXPECT_NEAR(kept, 1.0, 1e-10) << c.describe();
              }
              EXPECT_LE(kept, 1.0 + 1e-10) << c.describe();
            }
          }
          EXPECT_TRUE(checkedImpact) << c.describe();
          // A spinning box's energy wobbles by the rotation integrator's error, some 1e-10 of it
          // a step with no contact at all (2e-8 over this run), which is all a step may add.
          EXPECT_LE(largestGain, 1e-9 * energyBefore) << c.describe();
          EXPECT_LT((world.linearMomentum() - momentumBefore).norm(), 1e-12) << c.describe();
        }
      }
    }
  }
}

}  // namespace
}  // namespace tumble
