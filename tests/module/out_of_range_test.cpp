// Bodies absurdly far away or absurdly large. FCL's AABB tree segfaults once a collider lies
// around 1e160 m out, and libccd's penetration search loops forever on a 2^63 m cone, so Tumble
// refuses coordinates beyond kMaxCoordinate and sizes beyond kMaxShapeSize with tumble::Error.

#include <gtest/gtest.h>

#include <memory>

#include "scenes/builtin_scenes.h"
#include "support/expect_error.h"
#include "tumble/world.h"

namespace tumble::testing {
namespace {

TEST(ModuleRobustness, FarAwayBodiesAreRefusedBeforeTheyReachTheBroadphase) {
  World world;
  for (int i = 0; i < 100; ++i) {
    BodyDef def;
    def.shape = collision::Sphere{0.3};
    def.position = Vec3(i, 2.0, 0.0);
    world.createBody(def);
  }
  BodyDef far;
  far.shape = collision::Sphere{0.3};
  far.position = Vec3(0.0, 1e160, 0.0);
  EXPECT_TRUE(
      throwsErrorMentioning([&] { world.createBody(far); }, {"position", "1e+160", "1e7 m"}));
  const BodyId first = world.bodyIds().front();
  EXPECT_TRUE(throwsErrorMentioning(
      [&] {
        world.setPose(first, Pose{Vec3(2e7, 0.0, 0.0), Quat::Identity()});
      },
      {"position"}));
  world.step(1.0 / 60.0);  // and the world still steps
  EXPECT_EQ(world.bodyCount(), 100u);
}

TEST(ModuleRobustness, ABodyFlungBeyondTheWorldsExtentIsRefusedByTheStep) {
  WorldSettings settings;
  settings.gravity.setZero();
  World world(settings);
  BodyDef def;
  def.name = "comet";
  def.position = Vec3(0.0, 0.0, 9.9e6);
  def.linearVelocity = Vec3(0.0, 0.0, 1e7);  // reaches 1e7 m within one step
  const BodyId comet = world.createBody(def);
  EXPECT_TRUE(throwsErrorMentioning([&] { world.step(1.0 / 60.0); },
                                    {"comet", "beyond the world's bounds"}));
  EXPECT_EQ(world.body(comet).position(), def.position);  // restored
}

TEST(ModuleRobustness, HugeShapesAreRefusedNotStepped) {
  Scene scene = loadBuiltinScene("pile");
  ASSERT_TRUE(std::holds_alternative<collision::Cone>(scene.bodies[178].shape));
  scene.bodies[178].shape = collision::Cone{9223372036854775807.0, 0.309};
  EXPECT_TRUE(throwsErrorMentioning([&] { buildWorld(scene); }, {"radius", "1e5 m"}));
}

}  // namespace
}  // namespace tumble::testing
