// Speculative margins per pair: a pair's margin covers how far its two colliders may close on
// each other over the step, on top of the base margin, so colliders that move together keep the
// base margin and a fast one still finds what it is about to hit.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "tumble/collision/collision_world.h"
#include "tumble/error.h"

namespace tumble::collision::test {
namespace {

constexpr double kBase = 0.02;   // m
constexpr double kRadius = 0.5;  // m
constexpr double kGap = 0.3;     // m between the two spheres' surfaces

struct TwoSpheres {
  CollisionWorld world{CollisionSettings{kBase}};
  ColliderId left = 0, right = 0;

  // Along `axis`, 0.3 m apart: far outside the base margin.
  explicit TwoSpheres(const Vec3& axis) {
    ColliderDef def;
    def.shape = Sphere{kRadius};
    def.owner = 1;
    left = world.add(def);
    def.owner = 2;
    def.bodyPose.position = (2.0 * kRadius + kGap) * axis.normalized();
    right = world.add(def);
  }
};

const Vec3 kAxes[] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, -2, 0.5)};

TEST(SpeculativeMotion, RestingCollidersFarApartHaveNoManifold) {
  for (const Vec3& axis : kAxes) {
    TwoSpheres s(axis);
    s.world.update();
    EXPECT_TRUE(s.world.manifolds().empty());
    EXPECT_TRUE(s.world.candidatePairs().empty()) << "the broadphase grows boxes by the base only";
  }
}

TEST(SpeculativeMotion, AColliderAboutToCloseTheGapGetsASpeculativeContact) {
  for (const Vec3& axis : kAxes) {
    const Vec3 towards = axis.normalized();
    // Either side may do the closing, by travelling or by turning.
    for (int who = 0; who < 3; ++who) {
      TwoSpheres s(axis);
      if (who == 0) s.world.setSpeculativeMotion(s.left, 0.35 * towards, 0.0);
      if (who == 1) s.world.setSpeculativeMotion(s.right, -0.35 * towards, 0.0);
      if (who == 2) s.world.setSpeculativeMotion(s.right, Vec3::Zero(), 0.35);
      s.world.update();
      ASSERT_EQ(s.world.manifolds().size(), 1u) << "who " << who;
      const Manifold& m = s.world.manifolds().front();
      ASSERT_EQ(m.pointCount, 1u);
      EXPECT_NEAR(m.points[0].depth, -kGap, 1e-9) << "a gap, not an overlap";
    }
  }
}

TEST(SpeculativeMotion, CollidersTravellingTogetherKeepTheBaseMargin) {
  for (const Vec3& axis : kAxes) {
    for (const Vec3& travel : {Vec3(0, -0.4, 0), Vec3(0.35, 0, 0), Vec3(-0.2, 0.3, 0.1)}) {
      TwoSpheres s(axis);
      s.world.setSpeculativeMotion(s.left, travel, 0.0);
      s.world.setSpeculativeMotion(s.right, travel, 0.0);
      s.world.update();
      EXPECT_FALSE(s.world.candidatePairs().empty()) << "the boxes grow by each reach";
      EXPECT_TRUE(s.world.manifolds().empty()) << "their relative travel is zero";
    }
  }
}

TEST(SpeculativeMotion, AMarginJustShortOfTheGapFindsNothing) {
  TwoSpheres s(Vec3(1, 0, 0));
  // Half the base plus 0.2 m of travel: the ladder's rung that covers it is under 0.3 m.
  s.world.setSpeculativeMotion(s.left, Vec3(0.2, 0, 0), 0.0);
  s.world.update();
  EXPECT_TRUE(s.world.manifolds().empty());
}

TEST(SpeculativeMotion, ASteadyMotionKeepsReusingTheManifold) {
  // The ladder rounds the margin up, so a speed that changes a little from step to step leaves
  // the pair at its margin, and the cache can answer it. Two cubes: a ball's contact has a
  // closed form and never asks the cache.
  CollisionWorld world{CollisionSettings{kBase}};
  ColliderDef def;
  def.shape = Box{Vec3::Constant(kRadius)};
  def.owner = 1;
  const ColliderId left = world.add(def);
  def.owner = 2;
  def.bodyPose.position = Vec3(2.0 * kRadius + kGap, 0, 0);
  world.add(def);
  world.setSpeculativeMotion(left, Vec3(0.35, 0, 0), 0.0);
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  world.setSpeculativeMotion(left, Vec3(0.351, 0, 0), 0.0);
  world.update();
  ASSERT_EQ(world.manifolds().size(), 1u);
  EXPECT_EQ(world.pairCacheStats().reused, 1u);
}

TEST(SpeculativeMotion, BadMotionNamesTheFieldAndChangesNothing) {
  TwoSpheres s(Vec3(1, 0, 0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto expectRefused = [&](const Vec3& travel, double turn, const std::string& field) {
    try {
      s.world.setSpeculativeMotion(s.left, travel, turn);
      ADD_FAILURE() << "accepted " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expectRefused(Vec3(nan, 0, 0), 0.0, "travel");
  expectRefused(Vec3(0, 0, 0), -1.0, "turn");
  expectRefused(Vec3(0, 0, 0), std::numeric_limits<double>::infinity(), "turn");
  s.world.update();
  EXPECT_TRUE(s.world.manifolds().empty()) << "a refused motion is not kept";
  s.world.remove(s.right);
  try {
    s.world.setSpeculativeMotion(s.right, Vec3::Zero(), 0.0);
    ADD_FAILURE() << "accepted a removed collider";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("collider"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tumble::collision::test
