// The world drives its collision module: colliders follow bodies, contacts name bodies, ray casts
// return bodies. (Contact response is the solver's job and is tested with it.)

#include <gtest/gtest.h>

#include "support/expect_error.h"
#include "tumble/world.h"

namespace tumble {
namespace {

BodyDef ground() {
  BodyDef def;
  def.name = "ground";
  def.type = BodyType::Static;
  def.shape = collision::Box{Vec3(10.0, 0.5, 10.0)};
  def.position = Vec3(0.0, -0.5, 0.0);  // top face at y = 0
  return def;
}

BodyDef cubeAt(const Vec3& position) {
  BodyDef def;
  def.name = "cube";
  def.position = position;
  return def;
}

TEST(WorldCollision, ARestingCubeHasFourContactsNamingBothBodies) {
  World world;
  const BodyId floor = world.createBody(ground());
  const BodyId cube = world.createBody(cubeAt(Vec3(0.0, 0.499, 0.0)));  // 1 mm into the floor
  world.updateContacts();
  ASSERT_EQ(world.contacts().size(), 1u);
  const collision::Manifold& m = world.contacts()[0];
  const BodyId a = World::bodyOf(m.ownerA), b = World::bodyOf(m.ownerB);
  EXPECT_TRUE((a == floor && b == cube) || (a == cube && b == floor));
  EXPECT_EQ(m.pointCount, 4u);
  // The normal points from A to B: up if the floor is A.
  const Vec3 expectedNormal = a == floor ? Vec3(Vec3::UnitY()) : Vec3(-Vec3::UnitY());
  EXPECT_TRUE(m.normal.isApprox(expectedNormal, 1e-9));
  for (const collision::ContactPoint& p : m.contacts()) EXPECT_NEAR(p.depth, 0.001, 1e-6);
}

TEST(WorldCollision, CollidersFollowTheirBodiesThroughSteps) {
  WorldSettings settings;
  settings.gravity.setZero();
  World world(settings);
  world.createBody(ground());
  BodyDef def = cubeAt(Vec3(0.0, 3.0, 0.0));
  def.linearVelocity = Vec3(0.0, -6.0, 0.0);
  world.createBody(def);
  int stepsWithoutContact = 0;
  while (world.contacts().empty() && stepsWithoutContact < 100) {
    world.step(1.0 / 60.0);
    ++stepsWithoutContact;
  }
  // The cube's bottom reaches the floor (2.5 m at 6 m/s = 0.417 s = 25 steps) give or take the
  // speculative margin and one step of lag.
  EXPECT_GE(stepsWithoutContact, 23);
  EXPECT_LE(stepsWithoutContact, 27);
}

TEST(WorldCollision, SetPoseMovesTheColliderAtOnce) {
  World world;
  world.createBody(ground());
  const BodyId cube = world.createBody(cubeAt(Vec3(0.0, 5.0, 0.0)));
  world.updateContacts();
  EXPECT_TRUE(world.contacts().empty());
  world.setPose(cube, Pose{Vec3(2.0, 0.49, 1.0), Quat::Identity()});
  world.updateContacts();
  EXPECT_EQ(world.contacts().size(), 1u);
}

TEST(WorldCollision, RayCastReturnsTheBodyPointNormalAndDistance) {
  World world;
  world.createBody(ground());
  const BodyId cube = world.createBody(cubeAt(Vec3(1.0, 2.0, 0.0)));
  const auto hit = world.rayCast(Vec3(1.2, 10.0, 0.1), Vec3(0.0, -1.0, 0.0), 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->body, cube);
  EXPECT_NEAR(hit->distance, 7.5, 1e-12);  // top face at y = 2.5
  EXPECT_TRUE(hit->point.isApprox(Vec3(1.2, 2.5, 0.1), 1e-12));
  EXPECT_TRUE(hit->normal.isApprox(Vec3::UnitY(), 1e-12));
  EXPECT_FALSE(hit->startedInside);
  // Ray casts after a step see where the body is now.
  world.setLinearVelocity(cube, Vec3(0.0, 0.0, 60.0));
  world.step(1.0 / 60.0);  // moves 1 m along z (and falls 2.7 mm)
  const auto later = world.rayCast(Vec3(1.2, 10.0, 1.0), Vec3(0.0, -1.0, 0.0), 100.0);
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->body, cube);
  EXPECT_FALSE(world.rayCast(Vec3(1.2, 10.0, -0.7), Vec3(0.0, -1.0, 0.0), 7.0).has_value());
}

TEST(WorldCollision, CollisionMasksFilterPairs) {
  World world;
  world.createBody(ground());  // group 1
  BodyDef ghost = cubeAt(Vec3(0.0, 0.49, 0.0));
  ghost.collisionGroup = 2;
  ghost.collisionMask = 2;  // touches only group 2: not the floor
  world.createBody(ghost);
  world.updateContacts();
  EXPECT_TRUE(world.contacts().empty());
}

TEST(WorldCollision, DestroyingABodyEndsItsContacts) {
  World world;
  world.createBody(ground());
  const BodyId cube = world.createBody(cubeAt(Vec3(0.0, 0.49, 0.0)));
  world.updateContacts();
  ASSERT_EQ(world.contacts().size(), 1u);
  world.destroyBody(cube);
  world.updateContacts();
  EXPECT_TRUE(world.contacts().empty());
  EXPECT_EQ(world.collisionWorld().colliderCount(), 1u);
}

TEST(WorldCollision, BadRaysAreRejected) {
  World world;
  EXPECT_TRUE(testing::throwsErrorMentioning(
      [&] { world.rayCast(Vec3::Zero(), Vec3::Zero(), 1.0); }, {"direction"}));
}

}  // namespace
}  // namespace tumble

namespace tumble {
namespace {

TEST(WorldCollision, ContactEventsNameTheBodiesAndCarryTheImpulse) {
  World world;
  const BodyId floor = world.createBody(ground());
  const BodyId cube = world.createBody(cubeAt(Vec3(0.0, 1.0, 0.0)));  // 0.5 m above the floor
  int begins = 0, steps = 0;
  while (begins == 0 && steps < 120) {
    world.step(1.0 / 60.0);
    ++steps;
    begins = static_cast<int>(world.contactEvents(World::ContactEventKind::Begin).size());
  }
  ASSERT_EQ(begins, 1);
  const World::ContactEvent begin = world.contactEvents(World::ContactEventKind::Begin)[0];
  EXPECT_TRUE((begin.a == floor && begin.b == cube) || (begin.a == cube && begin.b == floor));
  for (int i = 0; i < 60; ++i) world.step(1.0 / 60.0);
  const auto persist = world.contactEvents(World::ContactEventKind::Persist);
  ASSERT_EQ(persist.size(), 1u);
  EXPECT_TRUE(world.contactEvents(World::ContactEventKind::Begin).empty());
  // Resting: the floor carries the weight, m g = 9.81 N, and the point lies on the floor.
  EXPECT_NEAR(persist[0].normalForce, 9.81, 0.01 * 9.81);
  EXPECT_NEAR(persist[0].point.y(), 0.0, 0.005);
  EXPECT_NEAR(std::abs(persist[0].normal.y()), 1.0, 1e-9);
  world.setPose(cube, Pose{Vec3(0.0, 5.0, 0.0), Quat::Identity()});
  world.step(1.0 / 60.0);
  const auto ended = world.contactEvents(World::ContactEventKind::End);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_TRUE(ended[0].a == cube || ended[0].b == cube);
  EXPECT_TRUE(world.contactEvents(World::ContactEventKind::Persist).empty());
}

// Each pair's speculative margin covers how far its own two bodies can close in the step: bodies
// falling side by side have none to cover, however fast, while a body falling onto a resting one
// is caught a step ahead.
TEST(WorldCollision, BodiesFallingTogetherGetNoSpeculativeContactButAFallOntoABodyDoes) {
  for (const Vec3& velocity : {Vec3(0, -12, 0), Vec3(8, -6, 3)}) {
    World world;
    BodyDef sphere = cubeAt(Vec3::Zero());
    sphere.shape = collision::Sphere{0.5};
    sphere.linearVelocity = velocity;
    for (int i = 0; i < 3; ++i) {
      sphere.position = Vec3(1.1 * i, 10.0, 0.0);  // 10 cm gaps, far beyond the base 2 cm
      world.createBody(sphere);
    }
    world.step(1.0 / 60.0);
    EXPECT_TRUE(world.contacts().empty()) << world.contacts().size() << " speculative manifolds";

    // A fourth, at rest 15 cm below the first: the fall closes the gap within the next step.
    sphere.linearVelocity = Vec3::Zero();
    sphere.position = world.body(world.bodyIds()[0]).position() - Vec3(0.0, 1.15, 0.0);
    world.createBody(sphere);
    world.step(1.0 / 60.0);
    EXPECT_EQ(world.contacts().size(), 1u) << "the falling sphere meets the resting one";
  }
}

}  // namespace
}  // namespace tumble
