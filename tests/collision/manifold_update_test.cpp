// What CollisionWorld::update() hands on from one update to the next: manifolds that begin, go on
// and end, speculative contacts, removal, the order of the manifolds, and which points the pair
// cache carried over. Point ids and impulses are the engine's (tests/dynamics/contact_cache_test).

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "collider_defs.h"
#include "contact_checks.h"
#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"
#include "tumble/collision/narrow_phase.h"

namespace tumble::collision::test {
namespace {

TEST(CollisionManifolds, AnchorsAreInTheBodyFrames) {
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

TEST(CollisionManifolds, BeginGoOnAndEndWithinTheSpeculativeMargin) {
  CollisionSettings settings;
  settings.speculativeMargin = 0.02;
  CollisionWorld world(settings);
  const ColliderId g = world.add(ground());
  const ColliderId ball = world.add(body(Sphere{0.5}, at(Vec3(0, 0.6, 0)), 7));
  world.update();  // gap 0.1: nothing
  EXPECT_TRUE(world.manifolds().empty());

  world.setBodyPose(ball, at(Vec3(0, 0.51, 0)));  // gap 0.01: a speculative contact
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  EXPECT_NEAR(world.manifolds()[0].points[0].depth, -0.01, 1e-9);
  EXPECT_EQ(world.manifolds()[0].a, g);
  EXPECT_EQ(world.manifolds()[0].b, ball);
  EXPECT_EQ(world.manifolds()[0].ownerA, 100u);
  EXPECT_EQ(world.manifolds()[0].ownerB, 7u);

  world.setBodyPose(ball, at(Vec3(0, 0.49, 0)));  // touching
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  EXPECT_NEAR(world.manifolds()[0].points[0].depth, 0.01, 1e-9);

  world.setBodyPose(ball, at(Vec3(0, 0.53, 0)));  // gap 0.03 > margin: dropped
  world.update();
  EXPECT_TRUE(world.manifolds().empty());
}

TEST(CollisionManifolds, RemovingAColliderEndsItsManifolds) {
  CollisionWorld world;
  world.add(ground());
  const ColliderId a = world.add(body(Sphere{0.5}, at(Vec3(0, 0.49, 0)), 1));
  const ColliderId b = world.add(body(Sphere{0.5}, at(Vec3(0.9, 0.49, 0)), 2));
  world.update();
  ASSERT_EQ(world.manifolds().size(), 3u);  // ground-a, ground-b, a-b
  world.remove(a);
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  EXPECT_EQ(world.manifolds()[0].b, b);
  EXPECT_FALSE(world.contains(a));
}

TEST(CollisionManifolds, ManifoldsAreSortedAndFindable) {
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
  const Manifold* m = world.findManifold(3, 2);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->a, 2u);
  EXPECT_EQ(m->b, 3u);
  EXPECT_NEAR(m->normal.x(), 1.0, 1e-9);  // from the lower id to the higher: +x
  EXPECT_EQ(world.findManifold(2, 5), nullptr);
}

TEST(CollisionManifolds, SameBodyStaticPairsAndMasksAreSkipped) {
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

TEST(CollisionManifolds, TheNarrowphasesPointsAreNewAndTheCachesNameTheirOldSelves) {
  CollisionWorld world;
  world.add(ground());
  const ColliderId box = world.add(body(Box{Vec3(0.5, 0.5, 0.5)}, at(Vec3(0, 0.495, 0)), 1));
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  ASSERT_EQ(world.manifolds()[0].pointCount, 4u);
  for (const ContactPoint& p : world.manifolds()[0].contacts())
    EXPECT_EQ(p.refreshedFrom, kNotRefreshed);
  const Manifold built = world.manifolds()[0];
  // A nudge well inside the pair cache's tolerance: the same points, refreshed in place.
  world.setBodyPose(box, at(Vec3(1e-7, 0.495, 0)));
  world.update();
  ASSERT_EQ(world.pairCacheStats().reused, 1u);
  const Manifold& refreshed = world.manifolds()[0];
  ASSERT_EQ(refreshed.pointCount, 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_LT(refreshed.points[i].refreshedFrom, built.pointCount);
    EXPECT_EQ(refreshed.points[i].localB, built.points[refreshed.points[i].refreshedFrom].localB);
  }
  // Far beyond it (a centimetre): built again, every point new to the collision world.
  world.setBodyPose(box, at(Vec3(0.01, 0.495, 0)));
  world.update();
  ASSERT_EQ(world.pairCacheStats().reused, 0u);
  for (const ContactPoint& p : world.manifolds()[0].contacts())
    EXPECT_EQ(p.refreshedFrom, kNotRefreshed);
}

// A ball's contact with the ground has a closed form, worked out afresh at every update however
// far the ball moved (no cache, no narrowphase): the same bits as the stateless collide(), and
// its one point continues the one before. A ball set off its body's origin gets its anchor in
// the body's frame.
TEST(CollisionManifolds, AClosedFormPairIsExactAtEveryUpdateAndItsPointGoesOn) {
  CollisionWorld world;
  world.add(ground());
  const Shape ball = Sphere{0.5};
  ColliderDef def = body(ball, at(Vec3(0, 0.49, 0)), 1);
  const ColliderId id = world.add(def);
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  EXPECT_EQ(world.pairCacheStats().closedForm, 1u);
  EXPECT_EQ(world.manifolds()[0].points[0].refreshedFrom, kNotRefreshed);
  const Pose moved = at(Vec3(0.05, 0.495, -0.03), rotation(0.4, Vec3(1, 2, 3).normalized()));
  world.setBodyPose(id, moved);
  world.update();
  EXPECT_EQ(world.pairCacheStats().closedForm, 1u);
  EXPECT_EQ(world.pairCacheStats().reused + world.pairCacheStats().narrowphase, 0u);
  const Manifold& m = world.manifolds()[0];
  const std::optional<Manifold> fresh =
      collide(ground().shape, ground().bodyPose, ball, moved, world.settings().speculativeMargin);
  ASSERT_TRUE(fresh);
  EXPECT_TRUE(sameContactBits(m, *fresh));
  EXPECT_EQ(m.points[0].refreshedFrom, 0u);

  CollisionWorld offset;
  offset.add(ground());
  def.localPose = at(Vec3(0.2, 0.0, 0.1), rotation(0.7, Vec3::UnitZ()));
  def.bodyPose = at(Vec3(-0.2, 0.48, -0.1), rotation(0.3, Vec3::UnitY()));
  offset.add(def);
  offset.update();
  ASSERT_EQ(offset.manifolds().size(), 1u);
  const ContactPoint& p = offset.manifolds()[0].points[0];
  const Vec3 centre = (def.bodyPose * def.localPose).position;
  const Vec3 onBall = def.bodyPose.transformPoint(p.localB);
  EXPECT_NEAR((onBall - centre).norm(), 0.5, 1e-15);
  EXPECT_NEAR(onBall.y(), centre.y() - 0.5, 1e-15);
  EXPECT_NEAR(p.depth, 0.5 - centre.y(), 1e-15);
}

TEST(CollisionManifolds, SameInputsGiveBitIdenticalManifolds) {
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
      ASSERT_EQ(first[i].points[k].refreshedFrom, second[i].points[k].refreshedFrom);
      ASSERT_EQ(first[i].points[k].depth, second[i].points[k].depth);
    }
  }
}

}  // namespace
}  // namespace tumble::collision::test
