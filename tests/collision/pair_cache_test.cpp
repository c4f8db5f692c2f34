// The pair cache: a manifold reused while its pair hardly moved must agree with the one the
// narrowphase would build at the same poses, in the motions where a stale one would hurt (a
// turning box, a cone rolling on its rim); a sphere rolling over an edge, whose contact has a
// closed form, is answered afresh at every step; a pair that moved past
// the tolerance is built again; the record survives a rollback. A pair found apart is not asked
// again until it could have closed the gap, and skipping it never changes an answer.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include "contact_checks.h"
#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"
#include "tumble/collision/narrow_phase.h"

namespace tumble::collision::test {
namespace {

constexpr double kMargin = 0.02;
constexpr double kDepthTolerance = 1e-4;   // m
constexpr double kNormalTolerance = 0.01;  // rad
// The motions below are given for a 1 mm tolerance and scaled to the cache's own, so that each
// step moves the same share of it.
constexpr double kScale = kPairCacheDistance / 1e-3;

ColliderDef staticBox(const Vec3& halfExtents, const Pose& pose) {
  ColliderDef def;
  def.shape = Box{halfExtents};
  def.bodyPose = pose;
  def.isStatic = true;
  def.owner = 1;
  return def;
}

ColliderDef moving(const Shape& shape, const Pose& pose) {
  ColliderDef def;
  def.shape = shape;
  def.bodyPose = pose;
  def.owner = 2;
  return def;
}

/// Why the manifold in the world differs from a fresh narrowphase at the same poses, or empty.
/// Every kept point must be a fresh point (depth within kDepthTolerance, position within the
/// cache's distance, which is how far a reference-face anchor may trail), and the deepest depths
/// must agree: a reused manifold may not hide penetration.
std::string disagreement(const Manifold& world, const Manifold& fresh) {
  const double angle = std::acos(std::clamp(world.normal.dot(fresh.normal), -1.0, 1.0));
  if (angle > kNormalTolerance) {
    return "normals " + std::to_string(angle) + " rad apart";
  }
  for (const ContactPoint& p : world.contacts()) {
    bool found = false;
    for (const ContactPoint& q : fresh.contacts()) {
      found = found || ((p.position - q.position).norm() <= kPairCacheDistance &&
                        std::abs(p.depth - q.depth) <= kDepthTolerance);
    }
    if (!found) {
      return "point at depth " + std::to_string(p.depth) + " has no fresh counterpart";
    }
  }
  if (std::abs(world.maxDepth() - fresh.maxDepth()) > kDepthTolerance) {
    return "deepest " + std::to_string(world.maxDepth()) + " vs fresh " +
           std::to_string(fresh.maxDepth());
  }
  return {};
}

struct Counts {
  std::size_t reused = 0;
  std::size_t built = 0;
  std::size_t closedForm = 0;
  std::size_t exact = 0;  // updates whose manifold was the narrowphase's to the last bit
};

/// Moves B along `path` (step -> pose) on A for `steps` updates, checking every manifold against
/// a fresh narrowphase. Both colliders' shape frames are their body frames.
Counts follow(const ColliderDef& a, const Shape& shapeB, const std::function<Pose(int)>& path,
              int steps) {
  CollisionWorld world;
  const ColliderId idA = world.add(a);
  const ColliderId idB = world.add(moving(shapeB, path(0)));
  Counts run;
  for (int step = 0; step < steps; ++step) {
    const Pose pose = path(step);
    world.setBodyPose(idB, pose);
    world.update();
    run.reused += world.pairCacheStats().reused;
    run.built += world.pairCacheStats().narrowphase;
    run.closedForm += world.pairCacheStats().closedForm;
    const std::optional<Manifold> fresh = collide(a.shape, a.bodyPose, shapeB, pose, kMargin);
    const Manifold* m = world.findManifold(idA, idB);
    EXPECT_EQ(m != nullptr, fresh.has_value()) << "step " << step;
    if (m != nullptr && fresh) {
      const std::string why = disagreement(*m, *fresh);
      EXPECT_TRUE(why.empty()) << "step " << step << ": " << why;
      run.exact += sameContactBits(*m, *fresh) ? 1 : 0;
    }
  }
  return run;
}

TEST(CollisionPairCache, ASlowlyTurningAndTiltingBoxOnABoxAgreesWithTheNarrowphase) {
  const ColliderDef floor = staticBox(Vec3(2.0, 0.5, 2.0), at(Vec3(0.0, -0.5, 0.0)));
  const Shape cube = Box{Vec3::Constant(0.5)};
  // Yaw 0.3 mrad a step (a corner moves 0.2 mm) while it tips to 0.6 degrees about a slanted
  // axis, so that corners rise and sink (at a 1 mm tolerance); the lowest corner 2 mm deep.
  const auto path = [&](int step) {
    const Quat q = rotation(3e-4 * kScale * step, Vec3::UnitY()) *
                   rotation(5e-5 * kScale * step, Vec3(1.0, 0.0, 0.3).normalized());
    Pose pose = at(Vec3(0.1, 0.0, -0.05), q);
    pose.position.y() = -lowestY(cube, pose) - 0.002;
    return pose;
  };
  const Counts run = follow(floor, cube, path, 200);
  EXPECT_GT(run.reused, 100u);  // the cache did serve this motion
  EXPECT_GT(run.built, 10u);    // and rebuilt as the box turned
}

TEST(CollisionPairCache, AConeRollingOnItsRimAgreesWithTheNarrowphase) {
  const ColliderDef floor = staticBox(Vec3(2.0, 0.5, 2.0), at(Vec3(0.0, -0.5, 0.0)));
  const Shape cone = Cone{0.4, 0.8};
  // Tilted 0.3 rad onto its rim, the tilt swinging about the vertical so that the touching rim
  // point runs round the rim; 1 mm deep.
  const auto path = [&](int step) {
    const Quat q = rotation(2e-4 * kScale * step, Vec3::UnitY()) * rotation(0.3, Vec3::UnitX());
    Pose pose = at(Vec3(0.0, 0.0, 0.0), q);
    pose.position.y() = -lowestY(cone, pose) - 0.001;
    return pose;
  };
  const Counts run = follow(floor, cone, path, 300);
  EXPECT_GT(run.reused, 100u);
  EXPECT_GT(run.built, 10u);
}

// A ball's contact has a closed form cheaper than the cache's test, so the world works it out
// afresh at every update: it is the narrowphase's own answer, to the last bit.
TEST(CollisionPairCache, ASphereRollingOverABoxEdgeIsTheNarrowphasesAnswerAtEveryStep) {
  const ColliderDef block = staticBox(Vec3::Constant(0.5), at(Vec3::Zero()));
  const double r = 0.25, sink = 0.001, speed = 2e-4 * kScale;  // m, m, m a step
  const Shape ball = Sphere{r};
  // Along the top face to the edge at x = 0.5, then over it, pivoting about the edge; turning
  // as it rolls.
  const auto path = [&](int step) {
    const double s = -0.02 + speed * step;
    const double arm = r - sink;
    Vec3 centre;
    if (s <= 0.0) {
      centre = Vec3(0.5 + s, 0.5 + arm, 0.0);
    } else {
      const double beta = s / arm;
      centre = Vec3(0.5 + arm * std::sin(beta), 0.5 + arm * std::cos(beta), 0.0);
    }
    return at(centre, rotation(-(0.02 + speed * step) / r, Vec3::UnitZ()));
  };
  // 60 degrees over the edge.
  const int steps = static_cast<int>(600 / kScale);
  const Counts run = follow(block, ball, path, steps);
  EXPECT_EQ(run.reused, 0u);
  EXPECT_EQ(run.built, 0u);
  EXPECT_EQ(run.closedForm, static_cast<std::size_t>(steps));
  EXPECT_EQ(run.exact, static_cast<std::size_t>(steps));
}

class CollisionPairCacheTolerance : public ::testing::Test {
protected:
  void SetUp() override {
    a = world.add(staticBox(Vec3(2.0, 0.5, 2.0), at(Vec3(0.0, -0.5, 0.0))));
    b = world.add(moving(cube, start));
    world.update();
    ASSERT_EQ(world.pairCacheStats().narrowphase, 1u);
    ASSERT_NE(world.findManifold(a, b), nullptr);
  }
  // Puts the cube at `pose`, updates, and says whether the manifold was reused.
  bool reusedAt(const Pose& pose) {
    world.setBodyPose(b, pose);
    world.update();
    EXPECT_EQ(world.pairCacheStats().reused + world.pairCacheStats().narrowphase, 1u);
    return world.pairCacheStats().reused == 1;
  }
  // The world's manifold is exactly what the narrowphase gives there.
  void expectFresh(const Pose& pose) {
    const std::optional<Manifold> fresh =
        collide(Box{Vec3(2.0, 0.5, 2.0)}, at(Vec3(0.0, -0.5, 0.0)), cube, pose,
                world.settings().speculativeMargin);
    const Manifold* m = world.findManifold(a, b);
    ASSERT_TRUE(fresh && m);
    ASSERT_EQ(m->pointCount, fresh->pointCount);
    for (std::size_t i = 0; i < m->pointCount; ++i) {
      EXPECT_EQ(m->points[i].depth, fresh->points[i].depth);
      EXPECT_EQ(m->points[i].position, fresh->points[i].position);
    }
  }

  const Shape cube = Box{Vec3::Constant(0.5)};
  const Pose start = at(Vec3(0.0, 0.499, 0.0));
  CollisionWorld world;
  ColliderId a = 0, b = 0;
};

TEST_F(CollisionPairCacheTolerance, ASlideWithinTheToleranceIsReusedAndPastItIsRebuilt) {
  EXPECT_TRUE(reusedAt(at(start.position + Vec3(0.9 * kPairCacheDistance, 0.0, 0.0))));
  // Measured from where it was built, not from the last step.
  const Pose past = at(start.position + Vec3(1.1 * kPairCacheDistance, 0.0, 0.0));
  EXPECT_FALSE(reusedAt(past));
  expectFresh(past);
  // Built again there, so the next small move is measured from there.
  EXPECT_TRUE(reusedAt(at(past.position + Vec3(0.0, 0.0, 0.5 * kPairCacheDistance))));
}

TEST_F(CollisionPairCacheTolerance, ATurnIsMeasuredAtTheShapesFarthestPoint) {
  // 0.8 mrad about the cube's centre moves its corners (0.87 m out) by 0.7 mm: reused; 1.5 mrad
  // moves them 1.3 mm although the centre stays: rebuilt (at a 1 mm tolerance).
  EXPECT_TRUE(reusedAt(at(start.position, rotation(8e-4 * kScale, Vec3::UnitY()))));
  const Pose turned = at(start.position, rotation(1.5e-3 * kScale, Vec3::UnitY()));
  EXPECT_FALSE(reusedAt(turned));
  expectFresh(turned);
}

TEST(CollisionPairCache, AZeroMarginTurnsTheCacheOff) {
  CollisionWorld world(CollisionSettings{0.0});
  world.add(staticBox(Vec3(2.0, 0.5, 2.0), at(Vec3(0.0, -0.5, 0.0))));
  world.add(moving(Box{Vec3::Constant(0.5)}, at(Vec3(0.0, 0.499, 0.0))));
  for (int i = 0; i < 3; ++i) {
    world.update();  // nothing moved, yet every update builds
    EXPECT_EQ(world.pairCacheStats().reused, 0u);
    EXPECT_EQ(world.pairCacheStats().narrowphase, 1u);
  }
}

TEST_F(CollisionPairCacheTolerance, AChangedMarginRebuilds) {
  CollisionSettings wider = world.settings();
  wider.speculativeMargin = 0.03;
  world.setSettings(wider);
  EXPECT_FALSE(reusedAt(start));
  expectFresh(start);
  EXPECT_TRUE(reusedAt(start));
}

TEST_F(CollisionPairCacheTolerance, APointLeavingTheMarginIsDroppedAndLeavingItWhollyRebuilds) {
  // Tipped so that its low edge is 1 mm deep and its high edge half a tolerance inside the
  // margin (19.5 mm up at a 1 mm tolerance).
  const double highEdge = kMargin - 0.5 * kPairCacheDistance;
  Pose tipped = at(Vec3::Zero(), rotation(std::asin(highEdge + 0.001), Vec3::UnitZ()));
  tipped.position.y() = -lowestY(cube, tipped) - 0.001;
  EXPECT_FALSE(reusedAt(tipped));
  ASSERT_EQ(world.findManifold(a, b)->pointCount, 4u);
  // 0.8 tolerances higher the high edge is past the margin: reused, with the low edge's points.
  const double lift = 0.8 * kPairCacheDistance;
  const Pose lifted = at(tipped.position + Vec3(0.0, lift, 0.0), tipped.orientation);
  EXPECT_TRUE(reusedAt(lifted));
  const Manifold& m = *world.findManifold(a, b);
  ASSERT_EQ(m.pointCount, 2u);
  for (const ContactPoint& p : m.contacts()) {
    EXPECT_NEAR(p.depth, 0.001 - lift, 1e-9);
  }
  const std::optional<Manifold> fresh =
      collide(Box{Vec3(2.0, 0.5, 2.0)}, at(Vec3(0.0, -0.5, 0.0)), cube, lifted, kMargin);
  ASSERT_TRUE(fresh);
  EXPECT_EQ(fresh->pointCount, 2u);
  // Lifted clear of the margin: no point is left, and the narrowphase finds the pair apart.
  world.setBodyPose(b, at(tipped.position + Vec3(0.0, 0.03, 0.0), tipped.orientation));
  world.update();
  EXPECT_EQ(world.pairCacheStats().reused, 0u);
  EXPECT_EQ(world.findManifold(a, b), nullptr);
}

TEST_F(CollisionPairCacheTolerance, TheBuildPoseSurvivesARollback) {
  ContactState saved;
  world.saveContactState(saved);
  ASSERT_TRUE(saved.manifolds.at(0).build.valid);
  const Pose near = at(start.position + Vec3(0.5 * kPairCacheDistance, 0.0, 0.0));
  EXPECT_TRUE(reusedAt(near));
  const Manifold first = *world.findManifold(a, b);
  world.restoreContactState(saved);
  EXPECT_TRUE(reusedAt(near));
  const Manifold again = *world.findManifold(a, b);
  ASSERT_EQ(first.pointCount, again.pointCount);
  for (std::size_t i = 0; i < first.pointCount; ++i) {
    EXPECT_EQ(first.points[i].position, again.points[i].position);
    EXPECT_EQ(first.points[i].depth, again.points[i].depth);
    EXPECT_EQ(first.points[i].refreshedFrom, again.points[i].refreshedFrom);
  }
  // And through a whole export and import.
  CollisionWorld copy;
  copy.importState(world.exportState());
  EXPECT_TRUE(copy.manifolds().at(0).build.valid);
}

TEST(CollisionPairCache, AReusedManifoldNamesThePointEachOfItsPointsWas) {
  CollisionWorld world;
  const ColliderId a = world.add(staticBox(Vec3(2.0, 0.5, 2.0), at(Vec3(0.0, -0.5, 0.0))));
  const ColliderId b = world.add(moving(Box{Vec3::Constant(0.5)}, at(Vec3(0.0, 0.499, 0.0))));
  world.update();
  const Manifold built = *world.findManifold(a, b);
  world.setBodyPose(b, at(Vec3(0.2 * kPairCacheDistance, 0.499, 0.0)));
  world.update();
  ASSERT_EQ(world.pairCacheStats().reused, 1u);
  const Manifold& m = *world.findManifold(a, b);
  ASSERT_EQ(m.pointCount, 4u);
  for (std::size_t i = 0; i < m.pointCount; ++i) {
    // Nothing was shed, so each point is the built one in the same place.
    EXPECT_EQ(m.points[i].refreshedFrom, i);
    EXPECT_EQ(m.points[i].localA, built.points[i].localA);
    EXPECT_EQ(m.points[i].localB, built.points[i].localB);
  }
}

TEST(CollisionPairCache, ASeparatedCandidateSkipsTheNarrowphaseOnlyWhenClearlyApart) {
  // Boxes turned 45 degrees: their world boxes overlap, the cubes are 3 cm apart.
  CollisionWorld world;
  const Quat turn = rotation(degrees(45.0), Vec3::UnitY());
  world.add(staticBox(Vec3::Constant(0.5), at(Vec3::Zero(), turn)));
  const double apart = 1.0 + 0.03;  // centre distance along the diagonal face normal
  const ColliderId b =
      world.add(moving(Box{Vec3::Constant(0.5)},
                       at(turn * Vec3(apart, 0.0, 0.0) + Vec3(0.0, 0.2, 0.0), turn)));
  world.update();
  ASSERT_EQ(world.candidatePairs().size(), 1u);
  EXPECT_EQ(world.pairCacheStats().separated, 1u);
  EXPECT_TRUE(world.manifolds().empty());
  // 1.5 cm apart, inside the 2 cm margin: the narrowphase runs and reports it.
  world.setBodyPose(b, at(turn * Vec3(1.015, 0.0, 0.0) + Vec3(0.0, 0.2, 0.0), turn));
  world.update();
  EXPECT_EQ(world.pairCacheStats().separated, 0u);
  EXPECT_EQ(world.pairCacheStats().narrowphase, 1u);
  ASSERT_EQ(world.manifolds().size(), 1u);
  EXPECT_NEAR(world.manifolds()[0].maxDepth(), -0.015, 1e-6);
}

// A sphere off a cone's slant near the apex, where the cone's bounding box is loose, so that the
// cheap bound cannot rule the pair out and the narrowphase has to measure the gap.
struct SphereOffASlant {
  const Shape cone = Cone{0.5, 1.0};
  const Shape ball = Sphere{0.2};
  // The slant's outward normal, (h, r) / L, and a point 80% of the way from the rim to the apex.
  const Vec3 normal = Vec3(1.0, 0.5, 0.0).normalized();
  const Vec3 onSlant = Vec3(0.1, 0.3, 0.0);

  Pose ballAt(double gap) const { return at(onSlant + (0.2 + gap) * normal); }
};

TEST(CollisionPairCache, APairFoundApartIsAskedAgainOnlyOnceItCouldHaveClosedTheGap) {
  const SphereOffASlant scene;
  CollisionWorld world;  // margin 2 cm
  const ColliderId cone = world.add(moving(scene.cone, at(Vec3::Zero())));
  ColliderDef ballDef = moving(scene.ball, scene.ballAt(0.04));
  ballDef.owner = 3;
  const ColliderId ball = world.add(ballDef);
  const auto update = [&](double gap) {
    world.setBodyPose(ball, scene.ballAt(gap));
    world.update();
    return world.pairCacheStats();
  };
  // 4 cm apart: measured once, then kept apart while it stays.
  EXPECT_EQ(update(0.04).narrowphase, 1u);
  EXPECT_EQ(world.findManifold(cone, ball), nullptr);
  EXPECT_EQ(update(0.04).keptApart, 1u);
  // 1.5 cm nearer, 2.5 cm apart: the gap exceeds the margin by 2 cm, so still kept.
  const PairCacheStats nearer = update(0.025);
  EXPECT_EQ(nearer.keptApart, 1u);
  EXPECT_EQ(world.findManifold(cone, ball), nullptr);
  // 2.5 cm nearer than when measured: it could be within the margin, so it is measured, and is.
  const PairCacheStats inside = update(0.015);
  EXPECT_EQ(inside.keptApart, 0u);
  ASSERT_NE(world.findManifold(cone, ball), nullptr);
  EXPECT_NEAR(world.findManifold(cone, ball)->maxDepth(), -0.015, kDepthTolerance);
}

/// Whether two manifold lists are the same to the bit in everything a later update reads.
::testing::AssertionResult sameManifolds(const std::vector<Manifold>& x,
                                         const std::vector<Manifold>& y) {
  if (x.size() != y.size()) {
    return ::testing::AssertionFailure() << x.size() << " vs " << y.size() << " manifolds";
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Manifold& m = x[i];
    const Manifold& n = y[i];
    const bool same =
        m.a == n.a && m.b == n.b && sameContactBits(m, n) &&
        m.build.relativePose.position == n.build.relativePose.position &&
        m.build.relativePose.orientation.coeffs() == n.build.relativePose.orientation.coeffs() &&
        m.build.margin == n.build.margin;
    if (!same) {
      return ::testing::AssertionFailure()
             << "manifold " << i << " (" << m.a << ", " << m.b << ") differs";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(CollisionPairCache, KeepingPairsApartNeverChangesWhatAnUpdateFinds) {
  // A cluster of cones, boxes and spheres, some touching and some a few centimetres apart,
  // jittering by up to 30 um and 0.1 mrad an update (so that a touching pair is now reused, now
  // built again) and now and then jumping by a centimetre, so that pairs come within the margin
  // and leave it. Before each update the world's state is imported into a second world,
  // which has no pairs kept apart and must find exactly what the first does.
  CollisionWorld world;
  std::vector<ColliderId> ids;
  std::vector<Pose> poses;
  const Shape shapes[3] = {Cone{0.3, 0.6}, Box{Vec3(0.25, 0.2, 0.3)}, Sphere{0.28}};
  for (int i = 0; i < 12; ++i) {
    const Pose pose =
        at(Vec3(0.56 * (i % 4), 0.0, 0.56 * (i / 4)), rotation(0.4 * i, Vec3(0.3, 1.0, 0.2 * i)));
    ColliderDef def = moving(shapes[i % 3], pose);
    def.owner = 10 + static_cast<std::uint64_t>(i);
    ids.push_back(world.add(def));
    poses.push_back(pose);
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  PairCacheStats total;
  for (int step = 0; step < 400; ++step) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const double reach = step % 25 == static_cast<int>(i) ? 1e-2 : 3e-5;
      poses[i].position += reach * Vec3(unit(random), unit(random), unit(random));
      poses[i].orientation = (rotation(1e-4 * unit(random), Vec3(unit(random), unit(random), 1.0)) *
                              poses[i].orientation)
                                 .normalized();
      world.setBodyPose(ids[i], poses[i]);
    }
    CollisionWorld fresh;
    fresh.importState(world.exportState());
    world.update();
    fresh.update();
    ASSERT_TRUE(sameManifolds(world.manifolds(), fresh.manifolds())) << "step " << step;
    total.keptApart += world.pairCacheStats().keptApart;
    total.narrowphase += world.pairCacheStats().narrowphase;
    total.reused += world.pairCacheStats().reused;
  }
  // The run exercised all three answers.
  EXPECT_GT(total.keptApart, 400u);
  EXPECT_GT(total.narrowphase, 400u);
  EXPECT_GT(total.reused, 400u);
}

}  // namespace
}  // namespace tumble::collision::test
