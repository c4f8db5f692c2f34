// Ray casts against hits worked out by hand for each shape: hit, miss, grazing, from inside;
// then through the world (nearest, masks, distance limit).

#include <gtest/gtest.h>

#include <cmath>

#include "geometry_oracle.h"
#include "tumble/collision/collision_world.h"
#include "tumble/collision/ray_cast.h"

namespace tumble::collision::test {
namespace {

// The hits below are closed-form; 1e-12 allows only round-off in the quadratic's terms.
constexpr double kTol = 1e-12;

void expectHit(const std::optional<ShapeRayHit>& hit, double distance, const Vec3& point,
               const std::optional<Vec3>& normal = std::nullopt, double tol = kTol) {
  ASSERT_TRUE(hit.has_value());
  EXPECT_FALSE(hit->startedInside);
  EXPECT_NEAR(hit->distance, distance, tol);
  EXPECT_LT((hit->point - point).norm(), 10 * tol) << hit->point.transpose();
  EXPECT_NEAR(hit->normal.norm(), 1.0, 1e-12);
  if (normal) {
    EXPECT_LT((hit->normal - *normal).norm(), 10 * tol) << hit->normal.transpose();
  }
}

TEST(CollisionRaySphere, HitMissGrazingInside) {
  const Shape s = Sphere{0.5};
  const Pose p = at(Vec3(1, 2, 3));
  expectHit(rayCast(s, p, Vec3(1, 2, -2), Vec3(0, 0, 7), 100), 4.5, Vec3(1, 2, 2.5),
            -Vec3::UnitZ());
  // Off-centre by 0.3: the chord's half-length is 0.4.
  expectHit(rayCast(s, p, Vec3(1.3, 12, 3), -Vec3::UnitY(), 100), 9.6, Vec3(1.3, 2.4, 3),
            Vec3(0.6, 0.8, 0));
  EXPECT_FALSE(rayCast(s, p, Vec3(1.51, 2, -2), Vec3::UnitZ(), 100));
  EXPECT_FALSE(rayCast(s, p, Vec3(1, 2, -2), Vec3::UnitZ(), 4.4));   // too short
  EXPECT_FALSE(rayCast(s, p, Vec3(1, 2, -2), -Vec3::UnitZ(), 100));  // pointing away
  // Tangent: touches at one point.
  expectHit(rayCast(s, p, Vec3(1.5, 2, -2), Vec3::UnitZ(), 100), 5.0, Vec3(1.5, 2, 3),
            Vec3::UnitX(), 1e-6);
  const auto inside = rayCast(s, p, Vec3(1.1, 2, 3), Vec3::UnitX(), 100);
  ASSERT_TRUE(inside);
  EXPECT_TRUE(inside->startedInside);
  EXPECT_EQ(inside->distance, 0.0);
  EXPECT_EQ(inside->point, Vec3(1.1, 2, 3));
}

TEST(CollisionRayBox, EveryFaceRotatedMissGrazingInside) {
  const Box b{Vec3(0.5, 1.0, 1.5)};
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const Vec3 origin = sign * 10.0 * Vec3::Unit(axis);
      const Vec3 face = sign * b.halfExtents[axis] * Vec3::Unit(axis);
      expectHit(rayCast(b, Pose{}, origin, -origin, 100), 10.0 - b.halfExtents[axis], face,
                sign * Vec3::Unit(axis));
    }
  }
  const Quat q = rotation(degrees(30), Vec3(0, 0, 1)) * rotation(degrees(20), Vec3(1, 0, 0));
  const Pose p = at(Vec3(1, 1, 1), q);
  expectHit(rayCast(b, p, p.transformPoint(Vec3(-10, 0.2, 0.3)), q * Vec3::UnitX(), 100), 9.5,
            p.transformPoint(Vec3(-0.5, 0.2, 0.3)), q * -Vec3::UnitX(), 1e-12);
  EXPECT_FALSE(rayCast(b, Pose{}, Vec3(-10, 1.01, 0), Vec3::UnitX(), 100));
  // Along the plane of the top face: grazes the edge at x = -0.5.
  const auto graze = rayCast(b, Pose{}, Vec3(-10, 1.0, 0), Vec3::UnitX(), 100);
  ASSERT_TRUE(graze);
  EXPECT_NEAR(graze->distance, 9.5, kTol);
  EXPECT_FALSE(rayCast(b, Pose{}, Vec3(-10, 1.0 + 1e-9, 0), Vec3::UnitX(), 100));
  const auto inside = rayCast(b, p, p.position, Vec3::UnitY(), 100);
  ASSERT_TRUE(inside);
  EXPECT_TRUE(inside->startedInside);
  EXPECT_LT((inside->normal + Vec3::UnitY()).norm(), 1e-15);
}

TEST(CollisionRayCone, SlantBaseApexMissGrazingInside) {
  const Cone c{0.5, 1.0};  // radius at height y is (0.5 - y) / 2
  const Vec3 slantNormal = Vec3(-1.0, 0.5, 0.0).normalized();
  expectHit(rayCast(c, Pose{}, Vec3(-10, 0, 0), Vec3::UnitX(), 100), 9.75, Vec3(-0.25, 0, 0),
            slantNormal);
  expectHit(rayCast(c, Pose{}, Vec3(0.2, -10, 0.1), Vec3::UnitY(), 100), 9.5, Vec3(0.2, -0.5, 0.1),
            -Vec3::UnitY());
  // From above, 0.1 off the axis: the slant's radius is 0.1 at y = 0.3.
  expectHit(rayCast(c, Pose{}, Vec3(0.1, 10, 0), -Vec3::UnitY(), 100), 9.7, Vec3(0.1, 0.3, 0),
            Vec3(2, 1, 0).normalized());
  expectHit(rayCast(c, Pose{}, Vec3(0, 10, 0), -Vec3::UnitY(), 100), 9.5, Vec3(0, 0.5, 0));
  EXPECT_FALSE(rayCast(c, Pose{}, Vec3(-10, 0, 0.26), Vec3::UnitX(), 100));
  EXPECT_FALSE(rayCast(c, Pose{}, Vec3(-10, -0.6, 0), Vec3::UnitX(), 100));
  EXPECT_FALSE(rayCast(c, Pose{}, Vec3(-10, 0.6, 0), Vec3::UnitX(), 100));  // above the apex
  // Tangent to the circle of radius 0.25 at y = 0.
  expectHit(rayCast(c, Pose{}, Vec3(-10, 0, 0.25), Vec3::UnitX(), 100), 10.0, Vec3(0, 0, 0.25),
            std::nullopt, 1e-6);
  const auto inside = rayCast(c, Pose{}, Vec3(0, -0.2, 0.1), Vec3::UnitX(), 100);
  ASSERT_TRUE(inside);
  EXPECT_TRUE(inside->startedInside);
  // Turned so the apex points along -x, placed at (0, 0, 2).
  const Pose p = at(Vec3(0, 0, 2), rotation(degrees(90), Vec3::UnitZ()));
  expectHit(rayCast(c, p, Vec3(-10, 0, 2), Vec3::UnitX(), 100), 9.5, Vec3(-0.5, 0, 2));
  expectHit(rayCast(c, p, Vec3(10, 0.1, 2.2), -Vec3::UnitX(), 100), 9.5, Vec3(0.5, 0.1, 2.2),
            Vec3::UnitX());
}

TEST(CollisionRayWorld, NearestHitMaskAndLimits) {
  CollisionWorld world;
  ColliderDef near;
  near.shape = Sphere{0.5};
  near.bodyPose = at(Vec3(0, 0, 3));
  near.owner = 11;
  near.group = 1;
  ColliderDef far;
  far.shape = Box{Vec3(1, 1, 1)};
  far.bodyPose = at(Vec3(0, 0, 8));
  far.owner = 22;
  far.group = 2;
  const ColliderId nearId = world.add(near);
  const ColliderId farId = world.add(far);
  EXPECT_FALSE(world.rayCast(Vec3::Zero(), Vec3::UnitX(), 100));

  const auto hit = world.rayCast(Vec3::Zero(), Vec3(0, 0, 2), 100);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->collider, nearId);
  EXPECT_EQ(hit->owner, 11u);
  EXPECT_NEAR(hit->distance, 2.5, kTol);
  EXPECT_LT((hit->normal + Vec3::UnitZ()).norm(), kTol);

  const auto masked = world.rayCast(Vec3::Zero(), Vec3::UnitZ(), 100, 2);
  ASSERT_TRUE(masked);
  EXPECT_EQ(masked->collider, farId);
  EXPECT_NEAR(masked->distance, 7.0, kTol);
  EXPECT_FALSE(world.rayCast(Vec3::Zero(), Vec3::UnitZ(), 6.9, 2));
  EXPECT_FALSE(world.rayCast(Vec3::Zero(), Vec3::UnitZ(), 100, 4));

  // Poses written later are what the ray sees.
  world.setBodyPose(nearId, at(Vec3(0, 0, 20)));
  const auto moved = world.rayCast(Vec3::Zero(), Vec3::UnitZ(), 100);
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->collider, farId);

  const auto inside = world.rayCast(Vec3(0, 0, 8), Vec3::UnitZ(), 100);
  ASSERT_TRUE(inside);
  EXPECT_TRUE(inside->startedInside);
  EXPECT_EQ(inside->collider, farId);
  EXPECT_EQ(inside->distance, 0.0);
}

}  // namespace
}  // namespace tumble::collision::test
