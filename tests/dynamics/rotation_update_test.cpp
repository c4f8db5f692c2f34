// Orientation updates on a free spin about a principal axis, where the exact answer is a
// rotation by |w| t about the fixed axis.

#include <gtest/gtest.h>

#include <cmath>

#include "tumble/world.h"

namespace tumble {
namespace {

double spinAngleAfterOneSecond(RotationUpdate update, AngularIntegrator integrator, double omega) {
  WorldSettings settings;
  settings.substeps = 1;  // one update per step of dt, so the per-step deficit is as derived
  settings.gravity.setZero();
  settings.rotationUpdate = update;
  settings.angularIntegrator = integrator;
  World world(settings);
  BodyDef def;
  def.shape = collision::Box{Vec3(0.5, 1.0, 1.5)};
  def.angularVelocity = Vec3(0.0, 0.0, omega);  // about a principal axis: no gyroscopic torque
  const BodyId id = world.createBody(def);
  for (int i = 0; i < 60; ++i) world.step(1.0 / 60.0);
  const Quat& q = world.body(id).orientation();
  // Signed angle about +z; the rotation stays about z, so the vector part is along z.
  EXPECT_NEAR(q.x(), 0.0, 1e-14);
  EXPECT_NEAR(q.y(), 0.0, 1e-14);
  return 2.0 * std::atan2(q.z(), q.w());
}

TEST(RotationUpdate, ExponentialMapGivesTheExactAngle) {
  const double omega = 2.5;  // 2.5 rad in one second: below pi, so the angle is unambiguous
  for (AngularIntegrator integrator :
       {AngularIntegrator::Tutorial, AngularIntegrator::ImplicitGyroscopic,
        AngularIntegrator::Symplectic2, AngularIntegrator::Symplectic4}) {
    EXPECT_NEAR(spinAngleAfterOneSecond(RotationUpdate::ExponentialMap, integrator, omega), omega,
                1e-12);
  }
}

TEST(RotationUpdate, TutorialUpdateLosesAngleAsTwoArctanPerStep) {
  const double omega = 2.5, dt = 1.0 / 60.0;
  const double angle =
      spinAngleAfterOneSecond(RotationUpdate::Tutorial, AngularIntegrator::Tutorial, omega);
  const double expected = 60.0 * 2.0 * std::atan(omega * dt / 2.0);
  EXPECT_NEAR(angle, expected, 1e-12);
  EXPECT_GT(omega - angle, 1e-5);  // the deficit is real: 2.5 - 60 * 2 atan(2.5/120) = 3.6e-4 rad
}

TEST(RotationUpdate, TutorialDeficitGrowsWithSpinRate) {
  // At |w| dt = 1 rad a step loses 1 - 2 atan(0.5) = 0.073 rad, 7%.
  const Quat q = integrateOrientation(Quat::Identity(), Vec3(60.0, 0.0, 0.0), 1.0 / 60.0,
                                      RotationUpdate::Tutorial);
  EXPECT_NEAR(q.angularDistance(Quat::Identity()), 2.0 * std::atan(0.5), 1e-14);
}

}  // namespace
}  // namespace tumble
