// The contact cache: point ids and impulses carried from one update to the next, whether the
// collision world refreshed a manifold or built it again, and the begin / persist / end events.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "collision/collider_defs.h"
#include "collision/geometry_oracle.h"
#include "tumble/collision/collision_world.h"
#include "tumble/contact_cache.h"

namespace tumble::collision::test {
namespace {

// A collision world and the cache beside it, updated together as the engine's world does.
struct Contacts {
  CollisionWorld world;
  ContactCache cache;

  void update() {
    world.update();
    cache.update(world.manifolds());
  }
  const ManifoldMemory& only() {
    EXPECT_EQ(cache.memories().size(), 1u);
    return cache.memories()[0];
  }
};

std::set<std::uint32_t> ids(const ManifoldMemory& m) {
  std::set<std::uint32_t> out;
  for (const PointMemory& p : m.contacts()) out.insert(p.id);
  return out;
}

// A ball's contact is worked out afresh at every update (a closed form, no anchors kept), and
// still goes on: rolling 5 cm a step across the floor, far past any anchor match, it keeps its
// point's id and impulses, with the friction impulse carried as one vector in the plane.
TEST(ContactCache, ARollingBallKeepsItsPointAndImpulses) {
  Contacts contacts;
  contacts.world.add(ground());
  const double r = 0.3;
  const ColliderId ball = contacts.world.add(body(Sphere{r}, at(Vec3(0, r - 0.002, 0)), 1));
  contacts.update();
  const std::uint32_t id = contacts.only().points[0].id;
  for (int step = 1; step <= 50; ++step) {
    const double x = 0.05 * step;
    contacts.world.setBodyPose(ball,
                               at(Vec3(x, r - 0.002, 0.5 * x), rotation(-x / r, Vec3::UnitZ())));
    contacts.cache.memories()[0].points[0].normalImpulse = 3.0 + step;
    contacts.cache.memories()[0].points[0].tangentImpulse = {0.1 * step, -0.2};
    const ManifoldMemory before = contacts.only();
    contacts.update();
    ASSERT_EQ(contacts.world.pairCacheStats().closedForm, 1u);
    const ManifoldMemory& m = contacts.only();
    const PointMemory& p = m.points[0];
    EXPECT_EQ(p.id, id);
    EXPECT_EQ(p.age, static_cast<std::uint32_t>(step));
    EXPECT_EQ(p.normalImpulse, 3.0 + step);
    const Vec3 friction = 0.1 * step * before.tangent1 - 0.2 * before.tangent2;
    EXPECT_LT(
        (p.tangentImpulse[0] * m.tangent1 + p.tangentImpulse[1] * m.tangent2 - friction).norm(),
        1e-14);
    EXPECT_EQ(contacts.cache.persistEvents().size(), 1u);
  }
}

TEST(ContactCache, RestingBoxKeepsItsPointIdsAndImpulsesFor100Updates) {
  Contacts contacts;
  const ColliderId g = contacts.world.add(ground());
  const ColliderId box =
      contacts.world.add(body(Box{Vec3(0.5, 0.5, 0.5)}, at(Vec3(0, 0.495, 0)), 1));
  contacts.update();
  ASSERT_EQ(contacts.only().pointCount, 4u);
  const std::set<std::uint32_t> first = ids(contacts.only());
  std::size_t rebuilt = 0;
  for (int step = 1; step <= 100; ++step) {
    // A resting body wobbles by round-off in a real solver: nudges of 1e-9 m and 1e-7 rad; every
    // tenth step one of half a millimetre, past the pair cache, so that matching carries the
    // points too.
    const double s = (step % 2 == 0 ? 1.0 : -1.0);
    const double slide = step % 10 == 0 ? 5e-4 : 0.0;
    contacts.world.setBodyPose(box, at(Vec3(slide + s * 1e-9, 0.495 + s * 1e-9, 0),
                                       rotation(1e-7 * s, Vec3(1, 0, 2))));
    // The solver writes impulses back; carried points must hand them on.
    for (PointMemory& p : contacts.cache.memories()[0].contacts()) {
      p.normalImpulse = 10.0 + p.id;
      p.tangentImpulse = {0.5 * p.id, -0.25};
    }
    contacts.update();
    rebuilt += contacts.world.pairCacheStats().narrowphase;
    const ManifoldMemory& m = contacts.only();
    EXPECT_EQ(m.a, g);
    EXPECT_EQ(m.b, box);
    ASSERT_EQ(ids(m), first) << "step " << step;
    for (const PointMemory& p : m.contacts()) {
      EXPECT_EQ(p.age, static_cast<std::uint32_t>(step));
      EXPECT_DOUBLE_EQ(p.normalImpulse, 10.0 + p.id);
      // The normal is +y to 1e-7, so the re-projected tangent impulses barely change.
      EXPECT_NEAR(p.tangentImpulse[0], 0.5 * p.id, 1e-6);
      EXPECT_NEAR(p.tangentImpulse[1], -0.25, 1e-6);
    }
    EXPECT_EQ(contacts.cache.beginEvents().size(), 0u);
    EXPECT_EQ(contacts.cache.persistEvents().size(), 1u);
    EXPECT_EQ(contacts.cache.endEvents().size(), 0u);
  }
  EXPECT_GE(rebuilt, 10u) << "both ways of carrying the points should have been taken";
}

TEST(ContactCache, RestingConeKeepsItsPointIds) {
  // Cones are where FCL's own point jumps; the clipped footprint must hold still.
  Contacts contacts;
  contacts.world.add(ground());
  ColliderDef def = body(Cone{0.5, 1.0}, at(Vec3(1, 0.245, 1)), 1);
  def.localPose = centroidLocalPose(def.shape);
  const ColliderId cone = contacts.world.add(def);
  contacts.update();
  ASSERT_GE(contacts.only().pointCount, 3u);
  const std::set<std::uint32_t> first = ids(contacts.only());
  for (int step = 1; step <= 100; ++step) {
    const double s = (step % 2 == 0 ? 1.0 : -1.0);
    contacts.world.setBodyPose(cone,
                               at(Vec3(1 + s * 1e-9, 0.245, 1), rotation(1e-6 * s, Vec3(1, 0, 1))));
    contacts.update();
    ASSERT_EQ(ids(contacts.only()), first) << "step " << step;
  }
}

TEST(ContactCache, SlidingBoxShedsAndGainsPointsWithoutLosingTheManifold) {
  Contacts contacts;
  contacts.world.add(ground());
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
  const ColliderId box = contacts.world.add(body(cube, poseAt(0), 1));
  contacts.update();
  ASSERT_EQ(contacts.only().pointCount, 4u);
  std::set<std::uint32_t> seen = ids(contacts.only());
  std::size_t carried = 0;
  std::size_t shedSteps = 0;
  for (int step = 1; step <= 200; ++step) {
    contacts.world.setBodyPose(box, poseAt(step));
    const std::set<std::uint32_t> before = ids(contacts.only());
    contacts.update();
    ASSERT_EQ(contacts.cache.memories().size(), 1u) << "step " << step;
    ASSERT_EQ(contacts.cache.persistEvents().size(), 1u);
    ASSERT_TRUE(contacts.cache.beginEvents().empty() && contacts.cache.endEvents().empty());
    const ManifoldMemory& m = contacts.only();
    ASSERT_GE(m.pointCount, 2u);
    shedSteps += m.pointCount == 2 ? 1 : 0;
    for (const PointMemory& p : m.contacts()) {
      carried += before.count(p.id);
      seen.insert(p.id);
    }
  }
  EXPECT_GT(shedSteps, 20u);
  // Two rocks each way: the raised edge's points come back with fresh ids each time.
  EXPECT_GE(seen.size(), 8u);
  EXPECT_GT(carried, 400u);  // points that stay in contact keep their ids while sliding
}

// A one-point manifold as the narrowphase would build it, normal turned by `angle` about z and
// B's anchor moved by `slide` along x.
Manifold builtManifold(double angle, double slide) {
  Manifold m;
  m.a = 1;
  m.b = 2;
  m.ownerA = 10;
  m.ownerB = 20;
  m.normal = rotation(angle, Vec3::UnitZ()) * Vec3::UnitY();
  tangentBasis(m.normal, m.tangent1, m.tangent2);
  m.pointCount = 1;
  m.points[0].localA = Vec3(0.0, 0.5, 0.0);
  m.points[0].localB = Vec3(slide, -0.5, 0.0);
  return m;
}

TEST(ContactCache, BuiltPointsMatchWithinTheMatchDistanceAndAngle) {
  struct Case {
    double angle, slide;
    bool matched;
  };
  for (const Case c :
       {Case{0.0, 0.0, true}, Case{0.0, 0.9 * kContactMatchDistance, true},
        Case{0.0, 1.1 * kContactMatchDistance, false}, Case{0.9 * kContactMatchAngle, 0.0, true},
        Case{1.1 * kContactMatchAngle, 0.0, false}}) {
    ContactCache cache;
    const Manifold before = builtManifold(0.0, 0.0);
    cache.update(std::span(&before, 1));
    cache.memories()[0].points[0].normalImpulse = 3.0;
    cache.memories()[0].points[0].tangentImpulse = {0.4, -0.2};
    const Manifold after = builtManifold(c.angle, c.slide);
    cache.update(std::span(&after, 1));
    const PointMemory& p = cache.memories()[0].points[0];
    const std::string where =
        "angle " + std::to_string(c.angle) + ", slide " + std::to_string(c.slide);
    EXPECT_EQ(p.age, c.matched ? 1u : 0u) << where;
    EXPECT_EQ(p.normalImpulse, c.matched ? 3.0 : 0.0) << where;
    EXPECT_EQ(p.id, c.matched ? 0u : 1u) << where << ": a new point takes an id not in use";
    if (c.matched) {
      // The friction impulse is a vector in the contact plane, carried into the new tangents:
      // what lies in the new plane is kept (the tangents here only turn about z with the normal).
      const Vec3 was = 0.4 * before.tangent1 - 0.2 * before.tangent2;
      const Vec3 now = p.tangentImpulse[0] * after.tangent1 + p.tangentImpulse[1] * after.tangent2;
      EXPECT_NEAR((now - (was - was.dot(after.normal) * after.normal)).norm(), 0.0, 1e-15) << where;
    }
  }
}

TEST(ContactCache, APointNamingNoEarlierPointIsMatchedInstead) {
  ContactCache cache;
  const Manifold before = builtManifold(0.0, 0.0);
  cache.update(std::span(&before, 1));
  cache.memories()[0].points[0].normalImpulse = 3.0;
  Manifold after = builtManifold(0.0, 0.001);
  after.points[0].refreshedFrom = 3;  // the previous manifold had one point
  cache.update(std::span(&after, 1));
  EXPECT_EQ(cache.memories()[0].points[0].age, 1u);
  EXPECT_EQ(cache.memories()[0].points[0].normalImpulse, 3.0);

  // Two points naming the same earlier point: matched, so that ids stay unique.
  Manifold twice = builtManifold(0.0, 0.0);
  twice.pointCount = 2;
  twice.points[1] = twice.points[0];
  twice.points[1].localA.x() += 0.5;
  twice.points[1].localB.x() += 0.5;
  twice.points[0].refreshedFrom = twice.points[1].refreshedFrom = 0;
  cache.update(std::span(&twice, 1));
  const ManifoldMemory& m = cache.memories()[0];
  EXPECT_NE(m.points[0].id, m.points[1].id);
  EXPECT_EQ(m.points[0].age, 2u) << "the point at the old anchors is the old point";
  EXPECT_EQ(m.points[1].age, 0u) << "the other is new";
}

TEST(ContactCache, EventsBeginPersistAndEnd) {
  Contacts contacts;
  const ColliderId g = contacts.world.add(ground());
  const ColliderId ball = contacts.world.add(body(Sphere{0.5}, at(Vec3(0, 0.6, 0)), 7));
  contacts.update();  // gap 0.1: nothing
  EXPECT_TRUE(contacts.cache.memories().empty());
  EXPECT_TRUE(contacts.cache.beginEvents().empty());

  contacts.world.setBodyPose(ball, at(Vec3(0, 0.51, 0)));  // a speculative contact
  contacts.update();
  ASSERT_EQ(contacts.cache.beginEvents().size(), 1u);
  EXPECT_EQ(contacts.cache.beginEvents()[0], (ContactPair{g, ball, 100, 7}));

  contacts.world.setBodyPose(ball, at(Vec3(0, 0.49, 0)));  // touching
  contacts.update();
  EXPECT_EQ(contacts.cache.persistEvents().size(), 1u);
  EXPECT_TRUE(contacts.cache.beginEvents().empty());

  contacts.world.setBodyPose(ball, at(Vec3(0, 0.53, 0)));  // beyond the margin: dropped
  contacts.update();
  EXPECT_TRUE(contacts.cache.memories().empty());
  ASSERT_EQ(contacts.cache.endEvents().size(), 1u);
  EXPECT_EQ(contacts.cache.endEvents()[0], (ContactPair{g, ball, 100, 7}));

  contacts.update();
  EXPECT_TRUE(contacts.cache.endEvents().empty());
}

TEST(ContactCache, RemovingAColliderEndsItsManifolds) {
  Contacts contacts;
  contacts.world.add(ground());
  const ColliderId a = contacts.world.add(body(Sphere{0.5}, at(Vec3(0, 0.49, 0)), 1));
  contacts.world.add(body(Sphere{0.5}, at(Vec3(0.9, 0.49, 0)), 2));
  contacts.update();
  ASSERT_EQ(contacts.cache.memories().size(), 3u);  // ground-a, ground-b, a-b
  contacts.world.remove(a);
  contacts.update();
  EXPECT_EQ(contacts.cache.memories().size(), 1u);
  EXPECT_EQ(contacts.cache.endEvents().size(), 2u);
  EXPECT_EQ(contacts.cache.persistEvents().size(), 1u);
}

TEST(ContactCache, AMarkUndoesOneUpdateByASwapAndASaveAnyNumber) {
  Contacts contacts;
  contacts.world.add(ground());
  const ColliderId box =
      contacts.world.add(body(Box{Vec3(0.5, 0.5, 0.5)}, at(Vec3(0, 0.495, 0)), 1));
  contacts.update();
  contacts.cache.memories()[0].points[0].normalImpulse = 2.0;
  const auto impulses = [&] {
    std::vector<double> out;
    for (const ManifoldMemory& m : contacts.cache.memories())
      for (const PointMemory& p : m.contacts()) out.push_back(p.normalImpulse + 1e3 * p.age);
    return out;
  };
  const std::vector<double> before = impulses();
  ContactCacheState saved;
  contacts.cache.save(saved);

  contacts.cache.markUndoPoint();
  contacts.world.setBodyPose(box, at(Vec3(0.01, 0.495, 0)));
  contacts.update();
  contacts.cache.memories()[0].points[0].normalImpulse = 5.0;
  ASSERT_NE(impulses(), before);
  EXPECT_TRUE(contacts.cache.undoToMark());
  EXPECT_EQ(impulses(), before);

  contacts.update();
  contacts.update();
  EXPECT_FALSE(contacts.cache.undoToMark()) << "only one update is kept";
  contacts.cache.restore(saved);
  EXPECT_EQ(impulses(), before);
}

}  // namespace
}  // namespace tumble::collision::test
