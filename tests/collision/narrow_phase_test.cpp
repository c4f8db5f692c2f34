// Narrowphase: every pair of {sphere, box, cone, ground box}, both orders, against geometry
// worked out by hand. Tolerances: pairs solved in closed form (sphere-sphere and sphere-box by
// Tumble itself, box-box by FCL) are checked to 1e-6 in depth and 1e-9 in normal; pairs with a cone
// go through libccd's MPR, which converges to about 1e-6 on support distances but leaves normals
// off by up to ~5e-4 on the slant for a sphere (measured: n = (0.8944, 0.0005, 0.4472)) and 1.6e-3
// for a box vertex pressed into it (measured here), so those are checked to 1e-4 in depth and 3e-3
// in normal.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "contact_checks.h"
#include "geometry_oracle.h"
#include "tumble/collision/narrow_phase.h"

namespace tumble::collision::test {
namespace {

const Shape kSphere = Sphere{0.5};
const Shape kBox = Box{Vec3(0.5, 0.5, 0.5)};
const Shape kSmallBox = Box{Vec3(0.3, 0.2, 0.4)};
const Shape kCone = Cone{0.5, 1.0};
const Shape kGround = Box{Vec3(5.0, 0.5, 5.0)};
const Pose kGroundPose = at(Vec3(0.0, -0.5, 0.0));  // top face at y = 0

constexpr double kConeNormal = 3e-3;
constexpr double kConeDepth = 1e-4;
const double kSlant = std::hypot(0.5, 1.0);

/// The pose with `orientation` whose lowest point is `depth` below the ground's top (y = 0).
Pose restingOnGround(const Shape& shape, const Quat& orientation, double depth, double x = 0.0,
                     double z = 0.0) {
  Pose pose = at(Vec3(x, 0.0, z), orientation);
  pose.position.y() = -depth - lowestY(shape, pose);
  return pose;
}

/// A cone on its side: the slant's outward normal (h, r)/L in the local x-y plane turned to -y.
Quat coneOnSide() {
  return rotation(-std::numbers::pi / 2.0 - std::atan2(0.5, 1.0), Vec3::UnitZ());
}

Expect normalDepth(const Vec3& n, double depth, double nTol = 1e-9, double dTol = 1e-6) {
  Expect e;
  e.normal = n;
  e.normalTolerance = nTol;
  e.depth = depth;
  e.depthTolerance = dTol;
  return e;
}

Expect cone(const Vec3& n, double depth, std::size_t minPoints = 1, std::size_t maxPoints = 4) {
  Expect e = normalDepth(n, depth, kConeNormal, kConeDepth);
  e.minPoints = minPoints;
  e.maxPoints = maxPoints;
  return e;
}

Expect points(Expect e, std::size_t minPoints, std::size_t maxPoints) {
  e.minPoints = minPoints;
  e.maxPoints = maxPoints;
  return e;
}

/// Each expected (x, z) has a point within 1e-6 of it.
void expectPointsAt(const Manifold& m, const std::vector<Eigen::Vector2d>& xz) {
  ASSERT_EQ(m.pointCount, xz.size());
  for (const auto& target : xz) {
    bool found = false;
    for (const ContactPoint& p : m.contacts()) {
      found = found || std::hypot(p.position.x() - target.x(), p.position.z() - target.y()) < 1e-6;
    }
    EXPECT_TRUE(found) << "no point at x=" << target.x() << " z=" << target.y();
  }
}

// ---------------------------------------------------------------- sphere-sphere

TEST(CollisionSphereSphere, RestingAlongY) {
  const Expect e = points(normalDepth(Vec3::UnitY(), 0.01), 1, 1);
  checkPair(kSphere, at(Vec3::Zero()), kSphere, at(Vec3(0, 0.99, 0)), e);
  checkRigidMotion(kSphere, at(Vec3::Zero()), kSphere, at(Vec3(0, 0.99, 0)), e);
}

TEST(CollisionSphereSphere, ObliqueDirection) {
  const Vec3 dir = Vec3(1, 2, 3).normalized();
  const Manifold m = checkPair(kSphere, at(Vec3(1, 1, 1)), kSphere, at(Vec3(1, 1, 1) + 0.95 * dir),
                               normalDepth(dir, 0.05));
  // The point lies on the line of centres, midway into the lens.
  EXPECT_LT((m.points[0].position - (Vec3(1, 1, 1) + 0.475 * dir)).norm(), 1e-9);
}

TEST(CollisionSphereSphere, DeepOverlap) {
  checkPair(kSphere, at(Vec3::Zero()), Sphere{0.3}, at(Vec3(0.2, 0, 0)),
            normalDepth(Vec3::UnitX(), 0.6));
}

TEST(CollisionSphereSphere, JustTouchingWithMargin) {
  checkPair(kSphere, at(Vec3::Zero()), kSphere, at(Vec3(0, 1.0, 0)),
            normalDepth(Vec3::UnitY(), 0.0, 1e-6, 1e-9), 0.01);
}

TEST(CollisionSphereSphere, SpeculativeGapInsideAndOutsideMargin) {
  checkPair(kSphere, at(Vec3::Zero()), kSphere, at(Vec3(0, 1.005, 0)),
            normalDepth(Vec3::UnitY(), -0.005, 1e-9, 1e-9), 0.01);
  EXPECT_FALSE(collide(kSphere, at(Vec3::Zero()), kSphere, at(Vec3(0, 1.02, 0)), 0.01));
  EXPECT_FALSE(collide(kSphere, at(Vec3::Zero()), kSphere, at(Vec3(0, 1.005, 0)), 0.0));
}

/// Numbers uniform in [lo, hi) from a fixed sequence, so that every run tries the same poses.
class Uniform {
public:
  explicit Uniform(std::uint64_t seed) : state_(seed) {}
  double operator()(double lo, double hi) {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state_ >> 11) * 0x1p-53;
  }

private:
  std::uint64_t state_;
};

// Two balls have a contact in closed form, so at any poses and radii it holds to round-off: the
// normal along the line of centres, the depth the radii's sum less the distance, and each anchor
// on its own ball's surface, where the other anchor lies along the normal by the depth.
TEST(CollisionSphereSphere, AnyPairIsExactToRoundOff) {
  Uniform uniform(12345);
  for (int trial = 0; trial < 200; ++trial) {
    const double ra = uniform(0.01, 2.0), rb = uniform(0.01, 2.0);
    const Vec3 direction = Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized();
    const double distance = (ra + rb) * uniform(0.2, 1.05);
    const Pose pa = at(Vec3(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5)),
                       rotation(uniform(0, 6.3), Vec3(uniform(-1, 1), 1.0, uniform(-1, 1))));
    const Pose pb = at(pa.position + distance * direction,
                       rotation(uniform(0, 6.3), Vec3(1.0, uniform(-1, 1), uniform(-1, 1))));
    const double margin = 0.1 * (ra + rb);
    const std::optional<Manifold> m = collide(Sphere{ra}, pa, Sphere{rb}, pb, margin);
    ASSERT_TRUE(m) << "trial " << trial;
    ASSERT_EQ(m->pointCount, 1u);
    const ContactPoint& p = m->points[0];
    const double scale = ra + rb + pa.position.norm();
    EXPECT_LT((m->normal - direction).norm(), 1e-14 * scale / distance);
    EXPECT_NEAR(p.depth, ra + rb - distance, 1e-14 * scale);
    EXPECT_NEAR(p.localA.norm(), ra, 1e-15 * ra * 4);
    EXPECT_NEAR(p.localB.norm(), rb, 1e-15 * rb * 4);
    const Vec3 onA = pa.transformPoint(p.localA), onB = pb.transformPoint(p.localB);
    EXPECT_LT((onA - onB - p.depth * m->normal).norm(), 1e-14 * scale);
    EXPECT_LT((p.position - 0.5 * (onA + onB)).norm(), 1e-14 * scale);
  }
}

TEST(CollisionSphereSphere, CoincidentCentresGiveAUnitNormal) {
  const Manifold m = checkPair(kSphere, at(Vec3::Zero()), kSphere, at(Vec3::Zero()), Expect{});
  EXPECT_GT(m.maxDepth(), 0.0);
}

// ---------------------------------------------------------------- sphere-box

// A ball and a box have a contact in closed form too: the box's nearest point to the ball's
// centre, or for a centre inside the box the nearest face. At any poses and sizes, with the centre
// outside the box, on a face, past an edge or a corner, or inside it, and in both orders: each
// anchor lies on its own surface, the depth is the radius less the centre's signed distance to
// the box, and moving the ball by the depth along the normal leaves the two just touching.
TEST(CollisionSphereBox, AnyPairIsExactToRoundOff) {
  Uniform uniform(777);
  int inside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 half(uniform(0.05, 2.0), uniform(0.05, 2.0), uniform(0.05, 2.0));
    const double r = uniform(0.02, 1.0);
    const Pose boxPose = at(Vec3(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5)),
                            rotation(uniform(0, 6.3), Vec3(uniform(-1, 1), 1.0, uniform(-1, 1))));
    // Each axis of the centre, in the box's frame, inside the slab or past one of its faces (by
    // at most 0.55 r, so that even past a corner the ball reaches the box).
    Vec3 local;
    for (int k = 0; k < 3; ++k) {
      const double pick = uniform(0, 1);
      local[k] = pick < 0.5 ? uniform(-1, 1) * half[k]
                            : (pick < 0.75 ? 1.0 : -1.0) * (half[k] + uniform(0.0, 0.55 * r));
    }
    const Vec3 centre = boxPose.transformPoint(local);
    const Pose ballPose =
        at(centre, rotation(uniform(0, 6.3), Vec3(1.0, uniform(-1, 1), uniform(-1, 1))));
    const Shape box = Box{half};
    const double sdf = signedDistance(box, boxPose, centre);
    inside += sdf < 0.0 ? 1 : 0;
    const double margin = 0.1 * r;
    const double scale = half.norm() + r + boxPose.position.norm();
    for (const bool ballFirst : {false, true}) {
      const std::optional<Manifold> m = ballFirst
                                            ? collide(Sphere{r}, ballPose, box, boxPose, margin)
                                            : collide(box, boxPose, Sphere{r}, ballPose, margin);
      ASSERT_TRUE(m) << "trial " << trial;
      ASSERT_EQ(m->pointCount, 1u);
      const ContactPoint& p = m->points[0];
      const Vec3 onA = (ballFirst ? ballPose : boxPose).transformPoint(p.localA);
      const Vec3 onB = (ballFirst ? boxPose : ballPose).transformPoint(p.localB);
      const Vec3 onBall = ballFirst ? onA : onB, onBox = ballFirst ? onB : onA;
      const Vec3 towardsBall = ballFirst ? Vec3(-m->normal) : m->normal;
      EXPECT_NEAR(m->normal.norm(), 1.0, 1e-15) << "trial " << trial;
      EXPECT_NEAR(p.depth, r - sdf, 1e-14 * scale) << "trial " << trial;
      EXPECT_NEAR((ballFirst ? p.localA : p.localB).norm(), r, 4e-15 * r);
      EXPECT_NEAR(signedDistance(box, boxPose, onBox), 0.0, 1e-14 * scale) << "trial " << trial;
      EXPECT_LT((onA - onB - p.depth * m->normal).norm(), 1e-14 * scale) << "trial " << trial;
      EXPECT_LT((p.position - 0.5 * (onBall + onBox)).norm(), 1e-14 * scale);
      EXPECT_NEAR(signedDistance(box, boxPose, centre + p.depth * towardsBall), r, 1e-13 * scale)
          << "trial " << trial;
    }
  }
  EXPECT_GT(inside, 20) << "the centres should reach inside the box as well";
}

TEST(CollisionSphereBox, RestingOnFace) {
  const Expect e = points(normalDepth(Vec3::UnitY(), 0.01), 1, 1);
  checkPair(kBox, at(Vec3::Zero()), kSphere, at(Vec3(0.1, 0.99, -0.2)), e);
  checkRigidMotion(kBox, at(Vec3::Zero()), kSphere, at(Vec3(0.1, 0.99, -0.2)), e);
}

TEST(CollisionSphereBox, OnAnEdge) {
  const Vec3 dir = Vec3(1, 1, 0).normalized();
  const Vec3 edge(0.5, 0.5, 0.1);
  const Manifold m =
      checkPair(kBox, at(Vec3::Zero()), kSphere, at(edge + 0.49 * dir), normalDepth(dir, 0.01));
  // The sphere reaches 0.01 past the edge; the point is midway.
  EXPECT_LT((m.points[0].position - (edge - 0.005 * dir)).norm(), 1e-6);
}

TEST(CollisionSphereBox, OnAVertex) {
  const Vec3 dir = Vec3(1, 1, 1).normalized();
  checkPair(kBox, at(Vec3::Zero()), kSphere, at(Vec3(0.5, 0.5, 0.5) + 0.49 * dir),
            normalDepth(dir, 0.01));
}

TEST(CollisionSphereBox, RotatedBox) {
  const Quat q = rotation(degrees(30.0), Vec3::UnitZ());
  checkPair(kBox, at(Vec3::Zero(), q), kSphere, at(q * Vec3(0.2, 0.99, 0.0)),
            normalDepth(q * Vec3::UnitY(), 0.01));
}

TEST(CollisionSphereBox, CentreInsideBox) {
  // Nearest face +y is 0.2 away, so the sphere must move 0.2 + 0.5 to clear it.
  checkPair(kBox, at(Vec3::Zero()), kSphere, at(Vec3(0, 0.3, 0)), normalDepth(Vec3::UnitY(), 0.7));
}

TEST(CollisionSphereBox, JustTouchingWithMargin) {
  checkPair(kBox, at(Vec3::Zero()), kSphere, at(Vec3(0, 1.0, 0)),
            normalDepth(Vec3::UnitY(), 0.0, 1e-6, 1e-9), 0.01);
}

TEST(CollisionSphereGround, Resting) {
  checkPair(kGround, kGroundPose, kSphere, at(Vec3(1, 0.49, 2)),
            points(normalDepth(Vec3::UnitY(), 0.01), 1, 1));
}

// ---------------------------------------------------------------- sphere-cone

TEST(CollisionSphereCone, OnTheApex) {
  const Expect e = cone(Vec3::UnitY(), 0.01, 1, 1);
  checkPair(kCone, at(Vec3::Zero()), kSphere, at(Vec3(0, 0.99, 0)), e);
  checkRigidMotion(kCone, at(Vec3::Zero()), kSphere, at(Vec3(0, 0.99, 0)), e);
}

TEST(CollisionSphereCone, OnTheSlant) {
  // The slant's outward normal is (h, r)/L; the sphere touches the slant's midpoint.
  const Vec3 s = Vec3(1.0, 0.5, 0.0) / kSlant;
  checkPair(kCone, at(Vec3::Zero()), kSphere, at(Vec3(0.25, 0, 0) + 0.49 * s), cone(s, 0.01, 1, 1));
}

TEST(CollisionSphereCone, UnderTheBase) {
  checkPair(kCone, at(Vec3::Zero()), kSphere, at(Vec3(0.1, -0.99, 0.1)),
            cone(-Vec3::UnitY(), 0.01, 1, 1));
}

TEST(CollisionSphereCone, OnTheBaseRim) {
  // Beyond the rim, between the base's normal (0,-1,0) and the slant's: the normal is the
  // direction from the rim point to the sphere's centre.
  const Vec3 rim(0.5, -0.5, 0.0);
  const Vec3 dir = Vec3(1, -1, 0).normalized();
  checkPair(kCone, at(Vec3::Zero()), kSphere, at(rim + 0.49 * dir), cone(dir, 0.01, 1, 1));
}

TEST(CollisionSphereCone, RotatedCone) {
  const Quat q = rotation(degrees(90.0), Vec3::UnitX());
  checkPair(kCone, at(Vec3(1, 0, 0), q), kSphere, at(Vec3(1, 0, 0) + q * Vec3(0, 0.99, 0)),
            cone(q * Vec3::UnitY(), 0.01, 1, 1));
}

TEST(CollisionSphereCone, DeepOverlap) {
  const Manifold m =
      checkPair(kCone, at(Vec3::Zero()), Sphere{0.2}, at(Vec3(0, -0.3, 0)), Expect{});
  EXPECT_GT(m.maxDepth(), 0.1);
}

TEST(CollisionSphereCone, JustTouchingWithMargin) {
  checkPair(kCone, at(Vec3::Zero()), kSphere, at(Vec3(0, 1.0, 0)), cone(Vec3::UnitY(), 0.0, 1, 1),
            0.01);
}

// ---------------------------------------------------------------- box-box

TEST(CollisionBoxBox, FaceOnGivesTheFourCornersOfTheOverlap) {
  const Pose top = at(Vec3(0.4, 0.69, 0.1));
  const Manifold m = checkPair(kBox, at(Vec3::Zero()), kSmallBox, top,
                               points(normalDepth(Vec3::UnitY(), 0.01), 4, 4));
  // The small box spans x in [0.1, 0.7], z in [-0.3, 0.5]; the big one ends at x = 0.5.
  expectPointsAt(m, {{0.1, -0.3}, {0.5, -0.3}, {0.5, 0.5}, {0.1, 0.5}});
  for (const ContactPoint& p : m.contacts()) {
    EXPECT_NEAR(p.depth, 0.01, 1e-9);
  }
}

TEST(CollisionBoxBox, RotatedFaceOn) {
  const Quat q = rotation(degrees(10.0), Vec3::UnitY());
  const Pose top = at(Vec3(0, 0.69, 0), q);
  const Manifold m = checkPair(kBox, at(Vec3::Zero()), kSmallBox, top,
                               points(normalDepth(Vec3::UnitY(), 0.01), 4, 4));
  std::vector<Eigen::Vector2d> corners;
  for (const auto& [x, z] : {std::pair{-0.3, -0.4}, {0.3, -0.4}, {0.3, 0.4}, {-0.3, 0.4}}) {
    const Vec3 c = q * Vec3(x, -0.2, z);
    corners.emplace_back(c.x(), c.z());
  }
  expectPointsAt(m, corners);
  checkRigidMotion(kBox, at(Vec3::Zero()), kSmallBox, top,
                   points(normalDepth(Vec3::UnitY(), 0.01), 4, 4));
}

TEST(CollisionBoxBox, OnAnEdgeGivesTwoPoints) {
  const Quat q = rotation(degrees(45.0), Vec3::UnitZ());
  const Pose top = at(Vec3(0, 0.49 + 0.5 * std::sqrt(2.0), 0), q);
  const Manifold m =
      checkPair(kBox, at(Vec3::Zero()), kBox, top, points(normalDepth(Vec3::UnitY(), 0.01), 2, 2));
  expectPointsAt(m, {{0.0, -0.5}, {0.0, 0.5}});
}

TEST(CollisionBoxBox, OnAVertexGivesOnePoint) {
  // Turn the corner direction (1, 1, 1) onto -y.
  const Quat q = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitY());
  const Pose top = at(Vec3(0.1, 0.49 + 0.5 * std::sqrt(3.0), -0.1), q);
  const Manifold m =
      checkPair(kBox, at(Vec3::Zero()), kBox, top, points(normalDepth(Vec3::UnitY(), 0.01), 1, 1));
  expectPointsAt(m, {{0.1, -0.1}});
}

TEST(CollisionBoxBox, DeepFaceOverlap) {
  checkPair(kBox, at(Vec3::Zero()), kSmallBox, at(Vec3(0, 0.4, 0)),
            points(normalDepth(Vec3::UnitY(), 0.3), 4, 4));
}

TEST(CollisionBoxBox, JustTouchingAndSpeculative) {
  checkPair(kBox, at(Vec3::Zero()), kSmallBox, at(Vec3(0, 0.7, 0)),
            points(normalDepth(Vec3::UnitY(), 0.0, 1e-9, 1e-9), 4, 4), 0.01);
  checkPair(kBox, at(Vec3::Zero()), kSmallBox, at(Vec3(0, 0.705, 0)),
            points(normalDepth(Vec3::UnitY(), -0.005, 1e-6, 1e-9), 4, 4), 0.01);
  EXPECT_FALSE(collide(kBox, at(Vec3::Zero()), kSmallBox, at(Vec3(0, 0.72, 0)), 0.01));
}

TEST(CollisionBoxBox, ZeroRelativeRotationAndCoincidentCentres) {
  const Manifold m = checkPair(kBox, at(Vec3(1, 2, 3)), kBox, at(Vec3(1, 2, 3)), Expect{});
  EXPECT_GT(m.maxDepth(), 0.0);
}

TEST(CollisionBoxGround, RestingGivesFourCorners) {
  const Pose pose = restingOnGround(kSmallBox, Quat::Identity(), 0.01, 1.0, -2.0);
  const Manifold m = checkPair(kGround, kGroundPose, kSmallBox, pose,
                               points(normalDepth(Vec3::UnitY(), 0.01), 4, 4));
  expectPointsAt(m, {{0.7, -2.4}, {1.3, -2.4}, {1.3, -1.6}, {0.7, -1.6}});
}

TEST(CollisionBoxGround, OnEdgeAndOnVertex) {
  const Quat edge = rotation(degrees(30.0), Vec3::UnitX());
  checkPair(kGround, kGroundPose, kSmallBox, restingOnGround(kSmallBox, edge, 0.01),
            points(normalDepth(Vec3::UnitY(), 0.01), 2, 2));
  const Quat vertex = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), -Vec3::UnitY());
  checkPair(kGround, kGroundPose, kBox, restingOnGround(kBox, vertex, 0.01),
            points(normalDepth(Vec3::UnitY(), 0.01), 1, 1));
}

TEST(CollisionGroundGround, OverlappingSlabs) {
  checkPair(kGround, kGroundPose, kGround, at(Vec3(3, -1.49, 1)),
            points(normalDepth(-Vec3::UnitY(), 0.01), 4, 4));
}

// ---------------------------------------------------------------- box-cone, cone-ground

/// A cone standing on its base must be held across the disc, not at one point.
void expectSpansBase(const Manifold& m, const Pose& conePose) {
  EXPECT_GE(m.pointCount, 3u);
  // An inscribed square covers 2/pi of the disc; 0.6 leaves room for other inscribed shapes.
  EXPECT_GE(footprintArea(m), 0.6 * std::numbers::pi * 0.25);
  for (const ContactPoint& p : m.contacts()) {
    const Vec3 local = conePose.inverseTransformPoint(p.position);
    EXPECT_LE(std::hypot(local.x(), local.z()), 0.5 + 1e-6);
    EXPECT_NEAR(local.y(), -0.5, 0.01);
  }
}

TEST(CollisionBoxCone, ConeOnItsBase) {
  const Shape wide = Box{Vec3(1.0, 0.5, 1.0)};
  const Pose pose = at(Vec3(0.1, 0.49 + 0.5, 0.2));
  const Manifold m = checkPair(wide, at(Vec3::Zero()), kCone, pose, cone(Vec3::UnitY(), 0.01, 3));
  expectSpansBase(m, pose);
  checkRigidMotion(wide, at(Vec3::Zero()), kCone, pose, cone(Vec3::UnitY(), 0.01, 3));
}

TEST(CollisionBoxCone, ConeOnItsBaseOverhangingAnEdge) {
  // Half the disc hangs past x = 0.5; every point must stay on the box's top face.
  const Pose pose = at(Vec3(0.5, 0.99, 0.0));
  const Manifold m = checkPair(kBox, at(Vec3::Zero()), kCone, pose, cone(Vec3::UnitY(), 0.01, 3));
  for (const ContactPoint& p : m.contacts()) {
    EXPECT_LE(p.position.x(), 0.5 + 1e-9);
  }
}

TEST(CollisionBoxCone, ConeOnItsSideGivesALine) {
  const Pose pose = at(Vec3(0, 0.5, 0)) * restingOnGround(kCone, coneOnSide(), 0.01);
  const Manifold m = checkPair(Box{Vec3(1, 0.5, 1)}, at(Vec3::Zero()), kCone, pose,
                               cone(Vec3::UnitY(), 0.01, 2, 2));
  EXPECT_NEAR((m.points[0].position - m.points[1].position).norm(), kSlant, 1e-3);
}

TEST(CollisionBoxCone, ApexDown) {
  const Pose pose = restingOnGround(kCone, rotation(std::numbers::pi, Vec3::UnitX()), 0.01);
  const Pose lifted = at(Vec3(0, 0.5, 0)) * pose;
  const Manifold m =
      checkPair(kBox, at(Vec3::Zero()), kCone, lifted, cone(Vec3::UnitY(), 0.01, 1, 1));
  EXPECT_LT(std::hypot(m.points[0].position.x(), m.points[0].position.z()), 1e-3);
}

TEST(CollisionBoxCone, TiltedOnItsRim) {
  const Pose pose =
      at(Vec3(0, 0.5, 0)) * restingOnGround(kCone, rotation(degrees(20.0), Vec3::UnitZ()), 0.01);
  checkPair(Box{Vec3(1, 0.5, 1)}, at(Vec3::Zero()), kCone, pose, cone(Vec3::UnitY(), 0.01, 1, 1));
}

TEST(CollisionBoxCone, BoxVertexIntoTheSlant) {
  // A box corner pokes 0.01 into the middle of the slant: one point, the slant's normal.
  const Vec3 s = Vec3(1.0, 0.5, 0.0) / kSlant;
  const Quat q = Quat::FromTwoVectors(Vec3(-1, -1, -1).normalized(), -s);
  const Vec3 corner = Vec3(0.25, 0.0, 0.0) - 0.01 * s;
  const Pose box = at(corner - q * Vec3(-0.5, -0.5, -0.5), q);
  const Manifold m = checkPair(kCone, at(Vec3::Zero()), kBox, box, cone(s, 0.01, 1, 1));
  EXPECT_LT((m.points[0].localB - Vec3(-0.5, -0.5, -0.5)).norm(), 1e-12);  // the vertex itself
}

TEST(CollisionBoxCone, DeepAndJustTouching) {
  const Manifold deep = checkPair(kBox, at(Vec3::Zero()), kCone, at(Vec3(0, 0.8, 0)), Expect{});
  EXPECT_GT(deep.normal.y(), 0.99);
  checkPair(kBox, at(Vec3::Zero()), kCone, at(Vec3(0, 1.0, 0)), cone(Vec3::UnitY(), 0.0, 3), 0.01);
  checkPair(kBox, at(Vec3::Zero()), kCone, at(Vec3(0, 1.005, 0)), cone(Vec3::UnitY(), -0.005, 3),
            0.01);
}

TEST(CollisionConeGround, OnItsBaseSpansTheDisc) {
  const Pose pose = restingOnGround(kCone, Quat::Identity(), 0.01, 2.0, 1.0);
  const Manifold m = checkPair(kGround, kGroundPose, kCone, pose, cone(Vec3::UnitY(), 0.01, 3));
  expectSpansBase(m, pose);
}

TEST(CollisionConeGround, FootprintDoesNotJumpUnderNudges) {
  // FCL's own single point jumps across the disc for these nudges (docs/collision.md, FCL 0.7
  // caveats).
  const Pose pose = restingOnGround(kCone, Quat::Identity(), 0.01);
  const Manifold base = *collide(kGround, kGroundPose, kCone, pose);
  Pose tilted = pose;
  tilted.orientation = rotation(1e-6, Vec3(1, 0, 1)) * pose.orientation;
  Pose shifted = pose;
  shifted.position.x() += 1e-9;
  for (const Pose& nudged : {tilted, shifted}) {
    const Manifold m = *collide(kGround, kGroundPose, kCone, nudged);
    ASSERT_EQ(m.pointCount, base.pointCount);
    for (std::size_t i = 0; i < m.pointCount; ++i) {
      // A 1e-6 rad tilt moves a rim point by 5e-7 m.
      EXPECT_LT((m.points[i].position - base.points[i].position).norm(), 1e-5);
    }
  }
}

TEST(CollisionConeGround, OnItsSideGivesALine) {
  const Pose pose = restingOnGround(kCone, coneOnSide(), 0.01, -1.0, 0.5);
  const Manifold m = checkPair(kGround, kGroundPose, kCone, pose, cone(Vec3::UnitY(), 0.01, 2, 2));
  EXPECT_NEAR((m.points[0].position - m.points[1].position).norm(), kSlant, 1e-3);
  for (const ContactPoint& p : m.contacts()) {
    EXPECT_NEAR(p.depth, 0.01, kConeDepth);
  }
}

TEST(CollisionConeGround, ApexDownAndRotatedAboutItsAxis) {
  const Quat down = rotation(std::numbers::pi, Vec3::UnitX()) * rotation(0.3, Vec3::UnitY());
  checkPair(kGround, kGroundPose, kCone, restingOnGround(kCone, down, 0.01),
            cone(Vec3::UnitY(), 0.01, 1, 1));
  const Quat spun = rotation(0.7, Vec3::UnitY());
  const Pose pose = restingOnGround(kCone, spun, 0.01);
  expectSpansBase(checkPair(kGround, kGroundPose, kCone, pose, cone(Vec3::UnitY(), 0.01, 3)), pose);
}

TEST(CollisionShapeGround, RotatedDeepAndJustTouchingForEveryShape) {
  const Quat tumbled = rotation(1.1, Vec3(0.3, 1.0, -0.7));
  for (const Shape& shape : {kSphere, kBox, kSmallBox, kCone}) {
    SCOPED_TRACE(shapeName(shape));
    const bool isCone = std::holds_alternative<Cone>(shape);
    const double nTol = isCone ? kConeNormal : 1e-9;
    const double dTol = isCone ? kConeDepth : 1e-6;
    // Any orientation resting 0.01 deep: the ground's face normal and the analytic depth.
    checkPair(kGround, kGroundPose, shape, restingOnGround(shape, tumbled, 0.01, 0.5, -0.5),
              normalDepth(Vec3::UnitY(), 0.01, nTol, dTol));
    checkPair(kGround, kGroundPose, shape, restingOnGround(shape, Quat::Identity(), 0.0),
              normalDepth(Vec3::UnitY(), 0.0, nTol, dTol), 0.01);
    // Deep: 0.2 into the 1 m slab, well short of its bottom.
    const Manifold deep = checkPair(kGround, kGroundPose, shape,
                                    restingOnGround(shape, Quat::Identity(), 0.2), Expect{});
    EXPECT_GT(deep.normal.y(), 0.999);
    EXPECT_NEAR(deep.maxDepth(), 0.2, isCone ? 1e-3 : 1e-6);
  }
}

// ---------------------------------------------------------------- cone-cone

TEST(CollisionConeCone, BaseOnApex) {
  checkPair(kCone, at(Vec3::Zero()), kCone, at(Vec3(0, 0.99, 0)), cone(Vec3::UnitY(), 0.01, 1, 1));
}

TEST(CollisionConeCone, BaseOnBase) {
  // A upside down (base up at y = 0.5), B upright 0.01 into it, offset so the discs overlap in
  // a lens.
  const Pose a = at(Vec3::Zero(), rotation(std::numbers::pi, Vec3::UnitX()));
  const Pose b = at(Vec3(0.3, 0.99, 0));
  const Manifold m = checkPair(kCone, a, kCone, b, cone(Vec3::UnitY(), 0.01, 3));
  for (const ContactPoint& p : m.contacts()) {
    EXPECT_LE(std::hypot(p.position.x(), p.position.z()), 0.5 + 1e-6);
    EXPECT_LE(std::hypot(p.position.x() - 0.3, p.position.z()), 0.5 + 1e-6);
  }
}

TEST(CollisionConeCone, SlantOnSlantGivesALine) {
  // B upside down beside A: their facing slants are parallel; B is shifted so they overlap by
  // 0.01 along A's slant normal (h, r)/L.
  const Vec3 s = Vec3(1.0, 0.5, 0.0) / kSlant;
  const double x = 0.5 - 0.01 * kSlant / 1.0;
  const Pose b = at(Vec3(x, 0, 0), rotation(std::numbers::pi, Vec3::UnitZ()));
  checkPair(kCone, at(Vec3::Zero()), kCone, b, cone(s, 0.01, 2, 2));
}

TEST(CollisionConeCone, CoincidentAndTouching) {
  const Manifold m = checkPair(kCone, at(Vec3::Zero()), kCone, at(Vec3::Zero()), Expect{});
  EXPECT_GT(m.maxDepth(), 0.0);
  checkPair(kCone, at(Vec3::Zero()), kCone, at(Vec3(0, 1.0, 0)), cone(Vec3::UnitY(), 0.0, 1, 1),
            0.01);
}

TEST(CollisionConeCone, APairWithinTheMarginIsReportedWhereGjkPutsItBeyond) {
  // Two cones of a pile: FCL's GJK distance put them 24.5 mm apart, beyond the 2 cm margin,
  // while they are 19.2 mm apart.
  const Shape a = Cone{0.211, 0.44};
  const Shape b = Cone{0.283, 0.367};
  const Pose poseA = at(Vec3(-0.86335334584689805, 0.09486102243568352, -0.56323950390757638),
                        Quat(-0.50786108940210928, -0.10065200416721784, -0.16160745826391584,
                             -0.84013648734113544));
  const Pose poseB = at(Vec3(-0.54226210164132382, 0.42451763809106358, -0.1543706084969092),
                        Quat(-0.62206110572597328, -0.28515074537345519, 0.0046367324726428105,
                             0.7291827849503304));
  const std::optional<Manifold> m = collide(a, poseA, b, poseB, 0.02);
  ASSERT_TRUE(m);
  // Each point pairs a point of A's surface with one of B's, the gap between them along the
  // normal; the nearest of B's is within the margin of A by the oracle.
  double nearest = 1e300;
  for (const ContactPoint& p : m->contacts()) {
    const Vec3 onA = poseA.transformPoint(p.localA);
    const Vec3 onB = poseB.transformPoint(p.localB);
    EXPECT_NEAR(signedDistance(a, poseA, onA), 0.0, 1e-6);
    EXPECT_NEAR(signedDistance(b, poseB, onB), 0.0, 1e-6);
    nearest = std::min(nearest, signedDistance(a, poseA, onB));
  }
  EXPECT_LT(nearest, 0.0195);
  EXPECT_NEAR(m->maxDepth(), -nearest, kConeDepth);
}

TEST(CollisionSphereSphere, NothingWhenApart) {
  EXPECT_FALSE(collide(kSphere, at(Vec3::Zero()), kSphere, at(Vec3(3, 0, 0))));
  EXPECT_FALSE(collide(kCone, at(Vec3::Zero()), kBox, at(Vec3(3, 0, 0)), 0.05));
}

}  // namespace
}  // namespace tumble::collision::test
