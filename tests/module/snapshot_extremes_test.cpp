// Every world createBody accepts restores from its own snapshot and continues bit for bit: bodies
// at the edges of the accepted ranges (masses, sizes, velocities, damping, positions), each kind
// of body, bodies asleep, and slots destroyed and reused. Which definitions createBody accepts is
// asked, not assumed, so the test follows the engine's limits wherever they move.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "support/world_fingerprint.h"
#include "tumble/error.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

using Bytes = std::vector<std::byte>;
constexpr double kHuge = std::numeric_limits<double>::max();
constexpr double kTiny = std::numeric_limits<double>::min();  // smallest normal
constexpr double kDenormal = std::numeric_limits<double>::denorm_min();

struct Candidate {
  std::string what;
  BodyDef def;
};

BodyDef ball(double radius = 0.2) {
  BodyDef def;
  def.shape = collision::Sphere{radius};
  def.position = Vec3(0.0, radius + 0.001, 0.0);
  return def;
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

std::vector<Candidate> candidates() {
  std::vector<Candidate> out;
  auto add = [&](std::string what, const std::function<void(BodyDef&)>& edit,
                 BodyDef def = ball()) {
    edit(def);
    def.name = what;
    out.push_back({std::move(what), std::move(def)});
  };
  for (const double mass : {kDenormal, kTiny, 1e-300, 1e-12, 1e12, 1e300, kHuge}) {
    add("mass " + number(mass), [&](BodyDef& d) { d.mass = mass; });
    add("box mass " + number(mass), [&](BodyDef& d) {
      d.mass = mass;
      d.shape = collision::Box{Vec3(0.3, 0.01, 2.0)};
      d.position.y() = 0.011;
    });
    add("density " + number(mass), [&](BodyDef& d) { d.density = mass; });
    add("mass properties " + number(mass), [&](BodyDef& d) {
      d.massProperties = MassProperties{mass, Vec3(mass, mass, 1.5 * mass)};
    });
    add("thin shell " + number(mass), [&](BodyDef& d) {
      d.mass = mass;
      d.massDistribution = MassDistribution::ThinShell;
    });
  }
  for (const double size : {kDenormal, kTiny, 1e-300, 1e-9, 1e5}) {
    add(
        "sphere " + number(size), [](BodyDef&) {}, ball(size));
    add("flat box " + number(size), [&](BodyDef& d) {
      d.shape = collision::Box{Vec3(1e5, size, 0.5)};
      d.position = Vec3(0.0, 3.0, 0.0);
    });
    add("cone " + number(size), [&](BodyDef& d) {
      d.shape = collision::Cone{size, 1e5 - size};
      d.position = Vec3(0.0, 1e5, 0.0);
    });
    add("huge cone mass " + number(size), [&](BodyDef& d) {
      d.shape = collision::Cone{1e5, size};
      d.mass = 1e300;
    });
  }
  for (const double speed : {1e-300, 1e3, 1e10, 1e300, kHuge}) {
    add("velocity " + number(speed), [&](BodyDef& d) {
      d.linearVelocity = Vec3(speed, -speed, 0.0);
      d.angularVelocity = Vec3(0.0, speed, -speed);
    });
    add("kinematic velocity " + number(speed), [&](BodyDef& d) {
      d.type = BodyType::Kinematic;
      d.linearVelocity = Vec3(0.0, 0.0, speed);
    });
  }
  for (const double factor : {0.0, 1e-300, 1e300, kHuge}) {
    add("resistances " + number(factor), [&](BodyDef& d) {
      d.linearDamping = factor;
      d.angularDamping = factor;
      d.friction = factor;
      d.rollingResistance = factor;
      d.spinningFriction = factor;
      d.gravityScale = -factor;
      d.restitution = 1.0;
    });
  }
  for (const double x : {-1e7, 1e7}) {
    add("far " + number(x), [&](BodyDef& d) { d.position = Vec3(x, x, -x); });
    add("far static " + number(x), [&](BodyDef& d) {
      d.type = BodyType::Static;
      d.position = Vec3(x, 0.0, x);
    });
  }
  add("orientation just inside unit", [&](BodyDef& d) {
    d.orientation = Quat(1.0 + 9e-7, 0.0, 0.0, 0.0);
    d.shape = collision::Box{Vec3(0.1, 0.2, 0.3)};
    d.angularVelocity = Vec3(1.0, 2.0, 3.0);
  });
  add("no groups", [&](BodyDef& d) {
    d.collisionGroup = 0;
    d.collisionMask = 0;
    d.name = std::string("\0\xff odd", 6);
  });
  add("long name", [&](BodyDef& d) { d.name = std::string(100000, 'x'); });
  return out;
}

std::unique_ptr<World> worldWith(const WorldSettings& settings) {
  auto world = std::make_unique<World>(settings);
  BodyDef floor;
  floor.name = "floor";
  floor.type = BodyType::Static;
  floor.shape = collision::Box{Vec3(5.0, 0.5, 5.0)};
  floor.position = Vec3(0.0, -0.5, 0.0);
  world->createBody(floor);
  BodyDef box;
  box.name = "box";
  box.shape = collision::Box{Vec3(0.2, 0.2, 0.2)};
  box.position = Vec3(1.0, 0.2, 0.0);
  world->createBody(box);
  return world;
}

// Steps the worlds side by side; a step refused in one must be refused in all, word for word.
::testing::AssertionResult continueTogether(const std::vector<World*>& worlds, int steps) {
  for (int i = 0; i < steps; ++i) {
    std::vector<std::string> errors;
    for (World* w : worlds) {
      errors.emplace_back();
      try {
        w->step(1.0 / 60.0);
      } catch (const Error& e) {
        errors.back() = e.what();
      }
    }
    const Bytes first = saveSnapshot(*worlds[0]);
    for (std::size_t k = 1; k < worlds.size(); ++k) {
      if (errors[k] != errors[0]) {
        return ::testing::AssertionFailure()
               << "step " << i << ": \"" << errors[0] << "\" vs \"" << errors[k] << "\"";
      }
      const std::vector<double> a = fingerprint(*worlds[0]), b = fingerprint(*worlds[k]);
      // Bits, not values: a NaN in a derived field (0 times an infinite inverse) equals itself
      // here.
      if (saveSnapshot(*worlds[k]) != first || a.size() != b.size() ||
          std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) != 0) {
        return ::testing::AssertionFailure() << "world " << k << " differs after step " << i;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Saves, restores into a fresh world and into a busy one, and runs all three on together.
::testing::AssertionResult restoresAndContinues(World& world, int steps) {
  const Bytes snapshot = saveSnapshot(world);
  World fresh;
  try {
    restoreSnapshot(fresh, snapshot);
  } catch (const Error& e) {
    return ::testing::AssertionFailure() << "its own snapshot was refused: " << e.what();
  }
  if (saveSnapshot(fresh) != snapshot)
    return ::testing::AssertionFailure() << "restored, it saves differently";
  std::unique_ptr<World> busy = worldWith(WorldSettings{});
  for (int i = 0; i < 5; ++i) busy->step(1.0 / 60.0);
  restoreSnapshot(*busy, snapshot);
  return continueTogether({&world, &fresh, busy.get()}, steps);
}

// Steps on; a body that makes a step fail ("step: body 'NAME' (index I) would get ...") is
// destroyed, so that the rest can go on and settle.
void stepDestroyingRunaways(World& world, int steps) {
  for (int i = 0; i < steps; ++i) {
    try {
      world.step(1.0 / 60.0);
    } catch (const Error& e) {
      const std::string message = e.what();
      const std::size_t at = message.find("(index ");
      ASSERT_NE(at, std::string::npos) << message;
      const auto index = static_cast<std::uint32_t>(std::stoul(message.substr(at + 7)));
      for (const BodyId id : world.bodyIds()) {
        if (id.index == index) world.destroyBody(id);
      }
    }
  }
}

TEST(ModuleSnapshotExtremes, EveryAcceptedBodyRestoresAndContinues) {
  int accepted = 0;
  for (const Candidate& c : candidates()) {
    for (const bool sleeping : {false, true}) {
      WorldSettings settings;
      settings.sleeping = sleeping;
      std::unique_ptr<World> world = worldWith(settings);
      BodyId id;
      try {
        id = world->createBody(c.def);
      } catch (const Error&) {
        continue;  // outside what the engine holds
      }
      ++accepted;
      // A force pending at the save, as large as the body accepts.
      for (const double f : {1e300, 1.0}) {
        try {
          world->addForce(id, Vec3(f, 0.0, -f));
          break;
        } catch (const Error&) {
        }
      }
      ASSERT_TRUE(restoresAndContinues(*world, 3)) << c.what << (sleeping ? ", sleeping" : "");
      for (int i = 0; i < 40; ++i) {
        try {
          world->step(1.0 / 60.0);
        } catch (const Error&) {
        }
      }
      ASSERT_TRUE(restoresAndContinues(*world, 10))
          << c.what << (sleeping ? ", sleeping" : "") << ", later";
    }
  }
  // The ordinary candidates at least must be accepted, or this tests nothing.
  EXPECT_GT(accepted, 60);
}

// All of the above in one world, with bodies asleep, slots destroyed and reused (one of them
// twice), manifolds pending for destroyed bodies, and kinematic and static bodies.
TEST(ModuleSnapshotExtremes, AMixedWorldWithSleepAndReusedSlotsRestoresAndContinues) {
  WorldSettings settings;
  settings.sleeping = true;
  std::unique_ptr<World> world = worldWith(settings);
  std::vector<BodyId> ids;
  int x = 0;
  for (const Candidate& c : candidates()) {
    BodyDef def = c.def;
    // Spread out near the floor, unless the candidate is about where it is.
    if (c.what.rfind("far", 0) != 0 && def.position.norm() < 10.0)
      def.position.x() += 0.6 * (x++ % 12) - 3.0;
    try {
      ids.push_back(world->createBody(def));
    } catch (const Error&) {
    }
  }
  stepDestroyingRunaways(*world, 150);
  bool asleep = false;
  for (const BodyId id : world->bodyIds()) asleep = asleep || world->body(id).isAsleep();
  EXPECT_TRUE(asleep) << "the mixed world should hold sleeping bodies";
  ASSERT_TRUE(restoresAndContinues(*world, 5));

  const std::vector<BodyId> live = world->bodyIds();
  for (std::size_t i = 2; i < live.size(); i += 3) world->destroyBody(live[i]);
  ASSERT_TRUE(restoresAndContinues(*world, 1));  // manifolds of destroyed bodies still pending
  BodyDef again = ball();
  again.position = Vec3(0.0, 1.0, 2.0);
  const BodyId reused = world->createBody(again);
  EXPECT_GE(reused.generation, 2u);
  world->destroyBody(reused);
  const BodyId twice = world->createBody(again);
  EXPECT_EQ(twice.index, reused.index);
  EXPECT_EQ(twice.generation, reused.generation + 1);
  ASSERT_TRUE(restoresAndContinues(*world, 30));
}

}  // namespace
}  // namespace tumble::testing
