// The angular-motion chapter's worked examples, and the quaternion facts its update relies on.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tumble/world.h"

namespace tumble {
namespace {

// The chapter's cone: tensor diag(0.25, 0.3, 0.25), so the inverse is diag(4, 3.333..., 4).
BodyDef chapterCone() {
  BodyDef def;
  def.shape = collision::Cone{0.5, 1.0};
  def.massProperties = MassProperties{1.0, Vec3(0.25, 0.3, 0.25)};
  return def;
}

WorldSettings noGravity() {
  WorldSettings settings;
  settings.gravity.setZero();
  return settings;
}

TEST(TutorialExamples, InverseInertiaOfTheChaptersCone) {
  World world(noGravity());
  const Body& cone = world.body(world.createBody(chapterCone()));
  EXPECT_TRUE(cone.inverseInertiaWorld().isApprox(
      Vec3(4.0, 1.0 / 0.3, 4.0).asDiagonal().toDenseMatrix(), 1e-15));
}

// The angular acceleration is read off one step: dw = h I^-1 tau exactly, for an initially still
// body (no gyroscopic term), so a tolerance of a few ulps of 40 rad/s^2 is fair.
Vec3 angularAccelerationFrom(const Vec3& torque, AngularIntegrator integrator) {
  WorldSettings settings = noGravity();
  settings.angularIntegrator = integrator;
  World world(settings);
  const BodyId id = world.createBody(chapterCone());
  world.addTorque(id, torque);
  const double dt = 1.0 / 60.0;
  world.step(dt);
  return world.body(id).angularVelocity() / dt;
}

TEST(TutorialExamples, TorqueAboutZGivesFortyRadiansPerSecondSquared) {
  for (AngularIntegrator integrator :
       {AngularIntegrator::Tutorial, AngularIntegrator::ImplicitGyroscopic,
        AngularIntegrator::Symplectic2, AngularIntegrator::Symplectic4}) {
    const Vec3 alpha = angularAccelerationFrom(Vec3(0, 0, 10), integrator);
    EXPECT_NEAR(alpha.z(), 40.0, 1e-9);
    EXPECT_NEAR(alpha.x(), 0.0, 1e-9);
    EXPECT_NEAR(alpha.y(), 0.0, 1e-9);
  }
}

TEST(TutorialExamples, PointBTorqueAboutYGivesMinus23Point57) {
  // The chapter prints point B's torque as (0,0,-7.071) but multiplies (0,-7.071,0); the latter
  // is the one that gives its answer (0,-23.57,0).
  const Vec3 alpha = angularAccelerationFrom(Vec3(0, -7.071, 0), AngularIntegrator::Tutorial);
  EXPECT_NEAR(alpha.y(), -23.57, 0.005);  // the chapter rounds to 4 significant figures
  EXPECT_NEAR(alpha.y(), -7.071 / 0.3, 1e-9);
  EXPECT_NEAR(alpha.x(), 0.0, 1e-12);
  EXPECT_NEAR(alpha.z(), 0.0, 1e-12);
}

TEST(Quaternion, ProductIsNotCommutative) {
  const Quat a(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
  const Quat b(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
  const Quat ab = a * b, ba = b * a;
  EXPECT_GT((ab.coeffs() - ba.coeffs()).norm(), 0.5);
  // Applying ab rotates by b first: z goes to x under b, then x stays x under a.
  EXPECT_TRUE((ab * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-15));
  EXPECT_TRUE((ba * Vec3::UnitZ()).isApprox(-Vec3::UnitY(), 1e-15));
}

TEST(Quaternion, ConjugateInvertsAUnitQuaternion) {
  const Quat q(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const Quat product = q * q.conjugate();
  EXPECT_NEAR(product.w(), 1.0, 1e-15);
  EXPECT_NEAR(product.vec().norm(), 0.0, 1e-15);
  const Vec3 v(0.3, -1.2, 2.0);
  EXPECT_TRUE((q.conjugate() * (q * v)).isApprox(v, 1e-15));
}

TEST(Quaternion, OrientationUpdateTurnsAboutTheWorldAxis) {
  // Angular velocity is in world space, so the increment multiplies from the left: a body already
  // turned 90 degrees about x, spun about world z, must keep its turned axis in the x-y plane.
  const Quat start(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
  const Quat next = integrateOrientation(start, Vec3(0, 0, 1), std::numbers::pi / 2,
                                         RotationUpdate::ExponentialMap);
  const Quat expected = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ())) * start;
  EXPECT_NEAR(next.angularDistance(expected), 0.0, 1e-14);
}

}  // namespace
}  // namespace tumble
