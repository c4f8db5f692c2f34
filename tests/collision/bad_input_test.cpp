// Bad input is rejected with tumble::Error naming the field, and leaves the world unchanged.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"
#include "tumble/collision/narrow_phase.h"
#include "tumble/collision/ray_cast.h"
#include "tumble/error.h"

namespace tumble::collision::test {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

template <class F>
void expectError(F&& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no tumble::Error; expected one naming " << fragment;
  } catch (const tumble::Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message \"" << e.what() << "\" does not name " << fragment;
  }
}

TEST(CollisionBadInput, ShapeSizesInTheWorld) {
  CollisionWorld world;
  for (double bad : {0.0, -1.0, kNaN, kInf, -kInf}) {
    ColliderDef def;
    def.shape = Sphere{bad};
    expectError([&] { world.add(def); }, "collider.shape.sphere.radius");
    def.shape = Box{Vec3(0.5, bad, 0.5)};
    expectError([&] { world.add(def); }, "collider.shape.box.half_extents[1]");
    def.shape = Cone{bad, 1.0};
    expectError([&] { world.add(def); }, "collider.shape.cone.radius");
    def.shape = Cone{0.5, bad};
    expectError([&] { world.add(def); }, "collider.shape.cone.height");
  }
  EXPECT_EQ(world.colliderCount(), 0u);
}

TEST(CollisionBadInput, MessagesCarryTheValue) {
  expectError([] { validate(Box{Vec3(0.5, 0.5, -2.5)}, "b"); }, "b.box.half_extents[2] = -2.5");
}

TEST(CollisionBadInput, PosesAndIds) {
  CollisionWorld world;
  ColliderDef def;
  def.bodyPose.position = Vec3(0, kNaN, 0);
  expectError([&] { world.add(def); }, "collider.body_pose.position");
  def.bodyPose = Pose{};
  def.localPose.orientation = Quat(2, 0, 0, 0);
  expectError([&] { world.add(def); }, "collider.local_pose.orientation");
  def.localPose.orientation = Quat(kNaN, 0, 0, 0);
  expectError([&] { world.add(def); }, "collider.local_pose.orientation");
  EXPECT_EQ(world.colliderCount(), 0u);

  def.localPose = Pose{};
  const ColliderId id = world.add(def);
  Pose bad;
  bad.position = Vec3(kInf, 0, 0);
  expectError([&] { world.setBodyPose(id, bad); }, "body_pose.position");
  EXPECT_EQ(world.worldAabb(id).min, Vec3::Constant(-0.5));  // unchanged
  expectError([&] { world.setBodyPose(id + 1, Pose{}); }, "collider = 2");
  expectError([&] { world.remove(99); }, "collider = 99");
  world.update();
  EXPECT_TRUE(world.manifolds().empty());
}

TEST(CollisionBadInput, SettingsNarrowphaseAndRays) {
  CollisionSettings s;
  s.speculativeMargin = -0.1;
  expectError([&] { CollisionWorld w(s); }, "settings.speculative_margin");
  CollisionWorld world;
  s = {};
  s.speculativeMargin = kNaN;
  expectError([&] { world.setSettings(s); }, "settings.speculative_margin");
  EXPECT_EQ(world.settings().speculativeMargin, CollisionSettings{}.speculativeMargin);

  expectError([] { collide(Sphere{-1}, Pose{}, Sphere{1}, Pose{}); }, "a.sphere.radius");
  expectError([] { collide(Sphere{1}, Pose{}, Cone{1, 0}, Pose{}); }, "b.cone.height");
  expectError([] { collide(Sphere{1}, Pose{}, Sphere{1}, Pose{}, kNaN); }, "margin");
  Pose bad;
  bad.orientation = Quat(0, 0, 0, 0);
  expectError([&] { collide(Sphere{1}, bad, Sphere{1}, Pose{}); }, "pose_a.orientation");

  expectError([&] { world.rayCast(Vec3::Zero(), Vec3::Zero(), 1.0); }, "|direction|");
  expectError([&] { world.rayCast(Vec3(kNaN, 0, 0), Vec3::UnitX(), 1.0); }, "origin");
  expectError([&] { world.rayCast(Vec3::Zero(), Vec3::UnitX(), -1.0); }, "max_distance");
  expectError([] { rayCast(Box{Vec3(1, 0, 1)}, Pose{}, Vec3::Zero(), Vec3::UnitX(), 1); },
              "shape.box.half_extents[1]");
  expectError([] { rayCast(Sphere{1}, Pose{}, Vec3::Zero(), Vec3(kInf, 0, 0), 1); }, "direction");
}

TEST(CollisionBadInput, HugeButFiniteInputStaysFinite) {
  // Extreme but legal sizes and positions (the largest size, kMaxShapeSize) must not produce NaN.
  const auto m = collide(Box{Vec3(kMaxShapeSize, 1, kMaxShapeSize)}, at(Vec3(0, -1, 0)),
                         Sphere{1e-3}, at(Vec3(5e4, 0.0005, -5e4)));
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->normal.allFinite());
  EXPECT_NEAR(m->maxDepth(), 0.0005, 1e-6);
  // One step past it is refused.
  EXPECT_THROW(collide(Box{Vec3(1e6, 1, 1e6)}, at(Vec3(0, -1, 0)), Sphere{1e-3}, at(Vec3::Zero())),
               Error);
}

}  // namespace
}  // namespace tumble::collision::test
