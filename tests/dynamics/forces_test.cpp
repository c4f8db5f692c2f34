// Forces, torques and impulses: torque from a force at a point, world-space inertia, and the
// invariance of the response under a change of orientation.

#include <gtest/gtest.h>

#include <numbers>

#include "support/quadrature.h"
#include "tumble/world.h"

namespace tumble {
namespace {

WorldSettings noGravity() {
  WorldSettings settings;
  settings.gravity.setZero();
  return settings;
}

BodyDef unequalBox(const Quat& orientation = Quat::Identity()) {
  BodyDef def;
  def.shape = collision::Box{Vec3(0.5, 1.0, 1.5)};
  def.mass = 2.0;
  def.orientation = orientation;
  def.position = Vec3(1.0, 2.0, -0.5);
  return def;
}

TEST(Forces, ForceAtTheCentreOfMassGivesNoTorque) {
  World world(noGravity());
  const BodyId id = world.createBody(unequalBox());
  world.addForceAtPosition(id, Vec3(3.0, -4.0, 5.0), world.body(id).position());
  EXPECT_EQ(world.body(id).torque(), Vec3::Zero());
  EXPECT_EQ(world.body(id).force(), Vec3(3.0, -4.0, 5.0));
}

TEST(Forces, OffCentreForceGivesRCrossF) {
  World world(noGravity());
  const BodyId id = world.createBody(unequalBox());
  const Vec3 force(0.0, 0.0, 10.0);
  const Vec3 point = world.body(id).position() + Vec3(0.5, 0.25, 0.0);
  world.addForceAtPosition(id, force, point);
  EXPECT_TRUE(world.body(id).torque().isApprox(Vec3(0.5, 0.25, 0.0).cross(force), 1e-15));
  EXPECT_TRUE(world.body(id).torque().isApprox(Vec3(2.5, -5.0, 0.0), 1e-15));
  // Accumulators add up and are cleared by the step.
  world.addForceAtPosition(id, force, point);
  EXPECT_TRUE(world.body(id).torque().isApprox(Vec3(5.0, -10.0, 0.0), 1e-15));
  world.step(1.0 / 60.0);
  EXPECT_EQ(world.body(id).torque(), Vec3::Zero());
  EXPECT_EQ(world.body(id).force(), Vec3::Zero());
}

TEST(Forces, WorldInertiaIsTheSimilarityTransform) {
  const Quat q(Eigen::AngleAxisd(0.9, Vec3(1.0, -2.0, 0.5).normalized()));
  World world(noGravity());
  const Body& body = world.body(world.createBody(unequalBox(q)));
  const Mat3 r = q.toRotationMatrix();
  const Mat3 expected = r * body.principalInertia().asDiagonal() * r.transpose();
  EXPECT_TRUE(body.inertiaWorld().isApprox(expected, 1e-14));
  EXPECT_TRUE((body.inertiaWorld() * body.inverseInertiaWorld()).isApprox(Mat3::Identity(), 1e-13));
  // Independent check: integrate the rotated solid box directly in world axes.
  const auto rotatedBox = testing::integrateSolidBox(Vec3(0.5, 1.0, 1.5), q);
  const Mat3 numeric = rotatedBox.inertiaAbout(Vec3::Zero()) * (body.mass() / rotatedBox.mass);
  EXPECT_TRUE(numeric.isApprox(expected, 1e-12));
  // The chapter's slip would be R I^-1 (no R^T); it differs for any non-trivial rotation.
  const Mat3 wrong = r * body.inverseInertiaBody().asDiagonal();
  EXPECT_FALSE(wrong.isApprox(body.inverseInertiaWorld(), 1e-3));
}

// The same body-relative push on the same body, in two orientations, must give the same
// body-relative change of velocity: physics does not depend on how the body happens to be turned.
struct BodyRelativeResponse {
  Vec3 linear, angular;
};

BodyRelativeResponse respond(const Quat& orientation, AngularIntegrator integrator) {
  WorldSettings settings = noGravity();
  settings.angularIntegrator = integrator;
  World world(settings);
  const BodyId id = world.createBody(unequalBox(orientation));
  const Vec3 localPoint(0.3, -0.8, 1.2), localForce(1.0, 4.0, -2.0);
  const Body& body = world.body(id);
  world.addForceAtPosition(id, orientation * localForce, body.pose().transformPoint(localPoint));
  for (int i = 0; i < 30; ++i) world.step(1.0 / 60.0);
  const Quat& q = world.body(id).orientation();
  return {q.conjugate() * world.body(id).linearVelocity(),
          q.conjugate() * world.body(id).angularVelocity()};
}

TEST(Forces, BodyRelativeResponseDoesNotDependOnOrientation) {
  const Quat turned(Eigen::AngleAxisd(2.1, Vec3(0.3, 1.0, -0.4).normalized()));
  for (AngularIntegrator integrator :
       {AngularIntegrator::Tutorial, AngularIntegrator::ImplicitGyroscopic,
        AngularIntegrator::Symplectic2, AngularIntegrator::Symplectic4}) {
    const BodyRelativeResponse a = respond(Quat::Identity(), integrator);
    const BodyRelativeResponse b = respond(turned, integrator);
    // Linear velocity is constant after the first step but expressed in the (rotating) body frame,
    // so compare in body axes after identical rotation histories; 1e-12 allows round-off of 30
    // steps.
    EXPECT_TRUE(a.angular.isApprox(b.angular, 1e-12))
        << a.angular.transpose() << " vs " << b.angular.transpose();
    EXPECT_TRUE(a.linear.isApprox(b.linear, 1e-12))
        << a.linear.transpose() << " vs " << b.linear.transpose();
    EXPECT_GT(a.angular.norm(), 0.01);  // the push really did spin the body
  }
}

TEST(Impulses, OffCentreImpulseChangesVelocityAtOnce) {
  World world(noGravity());
  const BodyId id = world.createBody(unequalBox());
  const Body& body = world.body(id);
  const Vec3 impulse(0.0, 2.0, 0.0), arm(0.5, 0.0, 1.0);
  world.applyImpulseAtPosition(id, impulse, body.position() + arm);
  EXPECT_TRUE(body.linearVelocity().isApprox(impulse / body.mass(), 1e-15));
  EXPECT_TRUE(
      body.angularVelocity().isApprox(body.inverseInertiaWorld() * arm.cross(impulse), 1e-15));
  world.applyAngularImpulse(id, Vec3(0.0, 0.0, 1.0));
  world.applyLinearImpulse(id, Vec3(1.0, 0.0, 0.0));
  EXPECT_NEAR(body.linearVelocity().x(), 0.5, 1e-15);
}

TEST(Impulses, StaticAndKinematicBodiesIgnoreForces) {
  World world;
  BodyDef def = unequalBox();
  def.type = BodyType::Static;
  const BodyId ground = world.createBody(def);
  def.type = BodyType::Kinematic;
  def.linearVelocity = Vec3(1.0, 0.0, 0.0);
  const BodyId mover = world.createBody(def);
  world.addForce(ground, Vec3(100, 0, 0));
  world.applyLinearImpulse(mover, Vec3(0, 100, 0));
  world.step(0.5);
  EXPECT_EQ(world.body(ground).position(), Vec3(1.0, 2.0, -0.5));
  // 0.5 s is taken as ten pieces of eight substeps: 80 additions leave about 1e-14 of round-off.
  EXPECT_TRUE(world.body(mover).position().isApprox(Vec3(1.5, 2.0, -0.5), 1e-13));
  EXPECT_EQ(world.body(mover).linearVelocity(), Vec3(1.0, 0.0, 0.0));
}

}  // namespace
}  // namespace tumble
