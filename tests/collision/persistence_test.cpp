// Persistence and events through CollisionWorld: ids and impulses carried over by matching
// anchors, begin / persist / end arrays, speculative contacts, removal.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"

namespace tumble::collision::test {
namespace {

ColliderDef ground() {
  ColliderDef def;
  def.shape = Box{Vec3(5.0, 0.5, 5.0)};
  def.bodyPose = at(Vec3(0.0, -0.5, 0.0));
  def.isStatic = true;
  def.owner = 100;
  return def;
}

ColliderDef body(const Shape& shape, const Pose& pose, std::uint64_t owner) {
  ColliderDef def;
  def.shape = shape;
  def.bodyPose = pose;
  def.owner = owner;
  return def;
}

std::set<std::uint32_t> ids(const Manifold& m) {
  std::set<std::uint32_t> out;
  for (const ContactPoint& p : m.contacts()) {
    out.insert(p.id);
  }
  return out;
}

TEST(CollisionPersistence, RestingBoxKeepsItsPointIdsFor100Updates) {
  CollisionWorld world;
  const ColliderId g = world.add(ground());
  const ColliderId box = world.add(body(Box{Vec3(0.5, 0.5, 0.5)}, at(Vec3(0, 0.495, 0)), 1));
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  ASSERT_EQ(world.manifolds()[0].pointCount, 4u);
  const std::set<std::uint32_t> first = ids(world.manifolds()[0]);
  for (int step = 1; step <= 100; ++step) {
    // A resting body wobbles by round-off in a real solver: nudges of 1e-9 m and 1e-7 rad.
    const double s = (step % 2 == 0 ? 1.0 : -1.0);
    world.setBodyPose(box,
                      at(Vec3(s * 1e-9, 0.495 + s * 1e-9, 0), rotation(1e-7 * s, Vec3(1, 0, 2))));
    // The solver writes impulses back; matched points must hand them on.
    for (ContactPoint& p : world.manifolds()[0].contacts()) {
      p.normalImpulse = 10.0 + p.id;
      p.tangentImpulse = {0.5 * p.id, -0.25};
    }
    world.update();
    ASSERT_EQ(world.manifolds().size(), 1u);
    const Manifold& m = world.manifolds()[0];
    EXPECT_EQ(m.a, g);
    EXPECT_EQ(m.b, box);
    ASSERT_EQ(ids(m), first) << "step " << step;
    for (const ContactPoint& p : m.contacts()) {
      EXPECT_EQ(p.age, static_cast<std::uint32_t>(step));
      EXPECT_DOUBLE_EQ(p.normalImpulse, 10.0 + p.id);
      // The normal is +y to 1e-7, so the re-projected tangent impulses barely change.
      EXPECT_NEAR(p.tangentImpulse[0], 0.5 * p.id, 1e-6);
      EXPECT_NEAR(p.tangentImpulse[1], -0.25, 1e-6);
    }
    EXPECT_EQ(world.beginEvents().size(), 0u);
    EXPECT_EQ(world.persistEvents().size(), 1u);
    EXPECT_EQ(world.endEvents().size(), 0u);
  }
}

TEST(CollisionPersistence, RestingConeKeepsItsPointIds) {
  // Cones are where FCL's own point jumps; the clipped footprint must hold still.
  CollisionWorld world;
  world.add(ground());
  ColliderDef def = body(Cone{0.5, 1.0}, at(Vec3(1, 0.245, 1)), 1);
  def.localPose = centroidLocalPose(def.shape);
  const ColliderId cone = world.add(def);
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  ASSERT_GE(world.manifolds()[0].pointCount, 3u);
  const std::set<std::uint32_t> first = ids(world.manifolds()[0]);
  for (int step = 1; step <= 100; ++step) {
    const double s = (step % 2 == 0 ? 1.0 : -1.0);
    world.setBodyPose(cone, at(Vec3(1 + s * 1e-9, 0.245, 1), rotation(1e-6 * s, Vec3(1, 0, 1))));
    world.update();
    ASSERT_EQ(world.manifolds().size(), 1u);
    ASSERT_EQ(ids(world.manifolds()[0]), first) << "step " << step;
  }
}

TEST(CollisionPersistence, AnchorsAreInTheBodyFrames) {
  // The cone's shape frame sits h/4 above its body origin (the centroid); anchors must include
  // that offset so the solver's lever arms start at the centre of mass.
  CollisionWorld world;
  world.add(ground());
  ColliderDef def = body(Cone{0.5, 1.0}, at(Vec3(0, 0.24, 0)), 1);
  def.localPose = centroidLocalPose(def.shape);
  ASSERT_NEAR(def.localPose.position.y(), 0.25, 1e-15);
  world.add(def);
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  for (const ContactPoint& p : world.manifolds()[0].contacts()) {
    // The base is h/4 below the centroid; the body sits 0.01 into the ground.
    EXPECT_NEAR(p.localB.y(), -0.25, 1e-6);
    EXPECT_NEAR(p.localA.y(), 0.5, 1e-6);  // the ground's top face in its own frame
    EXPECT_NEAR(p.depth, 0.01, 1e-4);
  }
}

TEST(CollisionPersistence, SlidingBoxShedsAndGainsPointsWithoutLosingTheManifold) {
  CollisionWorld world;
  world.add(ground());
  const Shape cube = Box{Vec3(0.5, 0.5, 0.5)};
  auto poseAt = [&](int step) {
    // Slides 5 mm a step (under the 2 cm match distance) while rocking about z by up to
    // 0.04 rad: at the peaks the raised edge is 4 cm up, beyond depth plus margin, so its two
    // points are shed; as the box settles back they return as new points.
    const double tilt = 0.04 * std::sin(2.0 * std::numbers::pi * step / 100.0);
    Pose p = at(Vec3(-2.0 + 0.005 * step, 0.0, 0.0), rotation(tilt, Vec3::UnitZ()));
    p.position.y() = -0.005 - lowestY(cube, p);
    return p;
  };
  const ColliderId box = world.add(body(cube, poseAt(0), 1));
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  ASSERT_EQ(world.manifolds()[0].pointCount, 4u);
  std::set<std::uint32_t> seen = ids(world.manifolds()[0]);
  std::size_t carried = 0;
  std::size_t shedSteps = 0;
  for (int step = 1; step <= 200; ++step) {
    world.setBodyPose(box, poseAt(step));
    const std::set<std::uint32_t> before = ids(world.manifolds()[0]);
    world.update();
    ASSERT_EQ(world.manifolds().size(), 1u) << "step " << step;
    ASSERT_EQ(world.persistEvents().size(), 1u);
    ASSERT_TRUE(world.beginEvents().empty() && world.endEvents().empty());
    const Manifold& m = world.manifolds()[0];
    ASSERT_GE(m.pointCount, 2u);
    shedSteps += m.pointCount == 2 ? 1 : 0;
    for (const ContactPoint& p : m.contacts()) {
      carried += before.count(p.id);
      seen.insert(p.id);
    }
  }
  EXPECT_GT(shedSteps, 20u);
  // Two rocks each way: the raised edge's points come back with fresh ids each time.
  EXPECT_GE(seen.size(), 8u);
  EXPECT_GT(carried, 400u);  // points that stay in contact keep their ids while sliding
}

TEST(CollisionPersistence, PointsMatchOnlyWhileTheNormalTurnsLessThanTheMatchAngle) {
  // A sphere rolled 0.3 rad around another: with a generous match distance only the normal's
  // turn can stop the match.
  for (const double matchAngle : {0.2, 0.5}) {
    CollisionSettings settings;
    settings.matchDistance = 1.0;
    settings.matchAngle = matchAngle;
    CollisionWorld world(settings);
    world.add(body(Sphere{0.5}, at(Vec3::Zero()), 1));
    const ColliderId b = world.add(body(Sphere{0.5}, at(Vec3(0, 0.99, 0)), 2));
    world.update();
    ASSERT_EQ(world.manifolds().size(), 1u);
    world.setBodyPose(b, at(rotation(0.3, Vec3::UnitZ()) * Vec3(0, 0.99, 0)));
    world.update();
    ASSERT_EQ(world.manifolds().size(), 1u);
    const ContactPoint& p = world.manifolds()[0].points[0];
    EXPECT_EQ(p.age, matchAngle > 0.3 ? 1u : 0u) << "match angle " << matchAngle;
  }
}

TEST(CollisionEvents, BeginPersistEndAndSpeculativeMargin) {
  CollisionSettings settings;
  settings.speculativeMargin = 0.02;
  CollisionWorld world(settings);
  const ColliderId g = world.add(ground());
  const ColliderId ball = world.add(body(Sphere{0.5}, at(Vec3(0, 0.6, 0)), 7));
  world.update();  // gap 0.1: nothing
  EXPECT_TRUE(world.manifolds().empty());
  EXPECT_TRUE(world.beginEvents().empty());

  world.setBodyPose(ball, at(Vec3(0, 0.51, 0)));  // gap 0.01: a speculative contact
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  EXPECT_NEAR(world.manifolds()[0].points[0].depth, -0.01, 1e-9);
  ASSERT_EQ(world.beginEvents().size(), 1u);
  EXPECT_EQ(world.beginEvents()[0], (ContactPair{g, ball, 100, 7}));

  world.setBodyPose(ball, at(Vec3(0, 0.49, 0)));  // touching
  world.update();
  EXPECT_NEAR(world.manifolds()[0].points[0].depth, 0.01, 1e-9);
  EXPECT_EQ(world.persistEvents().size(), 1u);
  EXPECT_TRUE(world.beginEvents().empty());

  world.setBodyPose(ball, at(Vec3(0, 0.53, 0)));  // gap 0.03 > margin: dropped
  world.update();
  EXPECT_TRUE(world.manifolds().empty());
  ASSERT_EQ(world.endEvents().size(), 1u);
  EXPECT_EQ(world.endEvents()[0], (ContactPair{g, ball, 100, 7}));

  world.update();
  EXPECT_TRUE(world.endEvents().empty());
}

TEST(CollisionEvents, RemovingAColliderEndsItsManifolds) {
  CollisionWorld world;
  world.add(ground());
  const ColliderId a = world.add(body(Sphere{0.5}, at(Vec3(0, 0.49, 0)), 1));
  const ColliderId b = world.add(body(Sphere{0.5}, at(Vec3(0.9, 0.49, 0)), 2));
  world.update();
  ASSERT_EQ(world.manifolds().size(), 3u);  // ground-a, ground-b, a-b
  world.remove(a);
  world.update();
  EXPECT_EQ(world.manifolds().size(), 1u);
  EXPECT_EQ(world.endEvents().size(), 2u);
  EXPECT_EQ(world.manifolds()[0].b, b);
  EXPECT_FALSE(world.contains(a));
}

TEST(CollisionEvents, ManifoldsAreSortedAndFindable) {
  CollisionWorld world;
  world.add(ground());
  for (int i = 0; i < 5; ++i) {
    world.add(body(Box{Vec3(0.3, 0.3, 0.3)}, at(Vec3(0.55 * i, 0.29, 0)), 10 + i));
  }
  world.update();
  const auto& ms = world.manifolds();
  ASSERT_EQ(ms.size(), 9u);  // 5 on the ground, 4 neighbours overlapping by 0.05
  for (std::size_t i = 1; i < ms.size(); ++i) {
    EXPECT_LT(std::pair(ms[i - 1].a, ms[i - 1].b), std::pair(ms[i].a, ms[i].b));
  }
  Manifold* m = world.findManifold(3, 2);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->a, 2u);
  EXPECT_EQ(m->b, 3u);
  EXPECT_NEAR(m->normal.x(), 1.0, 1e-9);  // from the lower id to the higher: +x
  EXPECT_EQ(world.findManifold(2, 5), nullptr);
}

TEST(CollisionEvents, SameBodyStaticPairsAndMasksAreSkipped) {
  CollisionWorld world;
  world.add(ground());
  ColliderDef staticBox = ground();
  staticBox.owner = 101;
  staticBox.bodyPose = at(Vec3(0, -0.4, 0));
  world.add(staticBox);  // static-vs-static: skipped
  ColliderDef left = body(Sphere{0.5}, at(Vec3(3, 2, 0)), 5);
  ColliderDef right = body(Sphere{0.5}, at(Vec3(3.5, 2, 0)), 5);  // same body: skipped
  world.add(left);
  world.add(right);
  ColliderDef ghost = body(Sphere{0.5}, at(Vec3(-3, 0.4, 0)), 6);
  ghost.group = 2;
  ghost.mask = 2;  // collides with group 2 only; the ground is group 1
  world.add(ghost);
  world.update();
  EXPECT_TRUE(world.candidatePairs().empty());
  EXPECT_TRUE(world.manifolds().empty());
}

TEST(CollisionDeterminism, SameInputsGiveBitIdenticalManifolds) {
  // Two worlds fed the same colliders and poses, one of them with the colliders added in a
  // different interleaving of removals, must agree bit for bit on every manifold.
  auto run = [](bool churn) {
    CollisionWorld world;
    world.add(ground());
    std::vector<ColliderId> ids;
    if (churn) {
      // Ids are never reused, so a removed collider shifts the later ids by one in both runs.
      world.remove(world.add(body(Sphere{1.0}, at(Vec3(50, 50, 50)), 999)));
    } else {
      world.add(body(Sphere{1.0}, at(Vec3(50, 50, 50)), 999));
    }
    for (int i = 0; i < 30; ++i) {
      const Shape shape = i % 3 == 0   ? Shape{Sphere{0.3}}
                          : i % 3 == 1 ? Shape{Box{Vec3(0.3, 0.25, 0.2)}}
                                       : Shape{Cone{0.3, 0.6}};
      ids.push_back(world.add(body(shape, at(Vec3(0.5 * (i % 6), 0.2, 0.5 * (i / 6))), i + 1)));
    }
    std::vector<Manifold> out;
    for (int step = 0; step < 20; ++step) {
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const double t = 0.01 * step + 0.1 * static_cast<double>(i);
        world.setBodyPose(ids[i], at(Vec3(0.5 * (i % 6) + 0.05 * std::sin(t), 0.2 - 0.002 * step,
                                          0.5 * (i / 6)),
                                     rotation(0.3 * std::cos(t), Vec3(1, 1, 0))));
      }
      world.update();
      out.insert(out.end(), world.manifolds().begin(), world.manifolds().end());
    }
    return out;
  };
  const std::vector<Manifold> first = run(false);
  const std::vector<Manifold> second = run(true);
  ASSERT_EQ(first.size(), second.size());
  ASSERT_GT(first.size(), 100u);
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_EQ(first[i].a, second[i].a);
    ASSERT_EQ(first[i].b, second[i].b);
    ASSERT_EQ(first[i].normal, second[i].normal);
    ASSERT_EQ(first[i].pointCount, second[i].pointCount);
    for (std::size_t k = 0; k < first[i].pointCount; ++k) {
      ASSERT_EQ(first[i].points[k].position, second[i].points[k].position);
      ASSERT_EQ(first[i].points[k].id, second[i].points[k].id);
      ASSERT_EQ(first[i].points[k].depth, second[i].points[k].depth);
    }
  }
}

}  // namespace
}  // namespace tumble::collision::test
