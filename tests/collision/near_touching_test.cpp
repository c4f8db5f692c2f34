// Normals of nearly touching and flat-on-flat pairs, where libccd's answers need help: poses
// recorded from stacks and piles that used to get normals degrees off (and contacts centimetres
// deep) from FCL alone.

#include <gtest/gtest.h>

#include <cmath>

#include "tumble/collision/narrow_phase.h"

namespace tumble::collision {
namespace {

double angleBetween(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

TEST(NearTouching, CubesSideBySideMicrometresApartGetTheFaceNormal) {
  // Two unit cubes of a pyramid row, 17 um apart and turned by 1e-5 rad: GJK's nearest points
  // gave a normal 4.4 degrees off, which made a 7.6 cm deep contact.
  const Box cube{Vec3::Constant(0.5)};
  const Pose a{Vec3(-0.49999673731180805, 2.4994551206530624, -1.9353086129668989e-05),
               Quat(0.99999999979968657, 1.8815631811744601e-05, 5.0618206490177379e-06,
                    4.5800479470849199e-06)};
  const Pose b{Vec3(0.50002000908519506, 2.4994541837144726, 3.0351257976746806e-06),
               Quat(0.99999999992558231, 1.1056543596910953e-05, 4.4675797733923927e-06,
                    -2.5746807113196881e-06)};
  const std::optional<Manifold> m = collide(cube, a, cube, b, 0.02);
  ASSERT_TRUE(m.has_value());
  // The faces are parallel to 3e-5 rad; the normal may be off by no more than that and the
  // points may not be deeper than the gap is narrow (tilt x half face = 1.5e-5 m).
  EXPECT_LT(angleBetween(m->normal, Vec3::UnitX()), 1e-4);
  EXPECT_EQ(m->pointCount, 4u);
  for (const ContactPoint& p : m->contacts()) {
    EXPECT_LT(p.depth, 1e-6);
    EXPECT_GT(p.depth, -5e-5);
  }
}

TEST(NearTouching, AConeStandingOnABoxGetsTheFloorNormalAndItsFootprint) {
  // A cone of a settled pile on its base, 0.14 mm into the floor and tilted 3e-4 rad: MPR gave
  // a normal 10 degrees off, so the manifold shrank to one rim point and the cone dropped.
  const Box floor{Vec3(4.0, 0.5, 4.0)};
  const Pose floorPose{Vec3(0.0, -0.5, 0.0), Quat::Identity()};
  const Cone cone{0.31897056102752686, 0.63794112205505371};
  const Quat q(-0.929729898297183, 0.0001910284755804225, -0.36824211955935804,
               0.00014526824447890624);
  const Vec3 centreOfMass(1.2221470183468555, 0.15950111603187314, -1.0003368857678741);
  const Pose conePose{centreOfMass + q * Vec3(0.0, cone.height / 4.0, 0.0), q};
  const std::optional<Manifold> m = collide(floor, floorPose, cone, conePose, 0.02);
  ASSERT_TRUE(m.has_value());
  EXPECT_LT(angleBetween(m->normal, Vec3::UnitY()), 1e-3);
  EXPECT_GE(m->pointCount, 3u);  // a footprint, not one rim point
  for (const ContactPoint& p : m->contacts()) EXPECT_LT(p.depth, 3e-4);
}

}  // namespace
}  // namespace tumble::collision
