// Coulomb friction is a cone, the same in every direction: a body sliding on a floor ends where a
// point mass with Coulomb friction ends, whichever way it is launched and however it is turned,
// and a slope tilted about a diagonal holds or slides at the friction angle.
//
// Why a point mass is the reference: while a body slides without turning, every contact point
// slips with the body's velocity, the solver bounds each point's friction impulse by mu times
// its normal impulse against that slip, and the normal impulses together carry the weight, so
// the centre of mass sees exactly the point mass's Coulomb deceleration mu g cos(a) against its
// velocity, plus the slope's g sin(a). The world integrates that with semi-implicit Euler at
// the substep h = dt / substeps (velocity first, then position), and so does the reference
// below, friction included as an impulse that stops the point within the substep instead of
// reversing it. What is left is the contact settling during the first substeps and the normal
// loads shifting forwards under the friction torque, both far below the 0.5% asked.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "support/bodies.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::cube;
using testing::degrees;
using testing::groundSlab;

constexpr double kG = 9.81;
constexpr double kMu = 0.5;

// A point mass on a plane with normal `normal`, launched at `velocity` (in the plane), under
// gravity and Coulomb friction kMu, integrated at substep h. Returns its displacement once it
// stops (or after `seconds`).
Vec3 pointMassSlide(const Vec3& normal, Vec3 velocity, const Vec3& gravity, double h,
                    double seconds) {
  const double normalLoad = -gravity.dot(normal);  // per unit mass
  const Vec3 alongPlane = gravity - gravity.dot(normal) * normal;
  Vec3 displacement = Vec3::Zero();
  for (int i = 0; i < static_cast<int>(std::lround(seconds / h)); ++i) {
    velocity += h * alongPlane;
    const double speed = velocity.norm(), stop = kMu * normalLoad * h;
    velocity = speed <= stop ? Vec3::Zero() : Vec3((1.0 - stop / speed) * velocity);
    displacement += h * velocity;
  }
  return displacement;
}

struct SlideCase {
  Quat tilt;         // of the floor
  double direction;  // rad, of the launch in the floor's plane, about its normal
  double yaw;        // rad, of the body about the floor's normal
  double speed;      // m/s
  double dt;         // s
  Vec3 halfExtents;  // m, of the box
  std::string describe() const {
    std::ostringstream out;
    out << "direction " << direction * 180.0 / 3.141592653589793 << " deg, yaw "
        << yaw * 180.0 / 3.141592653589793 << " deg, " << speed << " m/s, dt 1/"
        << std::lround(1.0 / dt) << ", half extents " << halfExtents.transpose() << ", floor tilt "
        << 2.0 * std::acos(std::min(1.0, std::abs(tilt.w()))) * 180.0 / 3.141592653589793 << " deg";
    return out.str();
  }
};

// A static slab whose top face passes through the origin with normal tilt * y.
BodyDef tiltedFloor(const Quat& tilt) {
  BodyDef slab = groundSlab(kMu);
  slab.orientation = tilt;
  slab.position = -(tilt * Vec3(0.0, 0.5, 0.0));
  return slab;
}

// Slides the box as in `c` for `seconds` and compares its displacement with the point mass's.
void expectSlideMatchesPointMass(const SlideCase& c, double seconds) {
  WorldSettings settings;
  World world(settings);
  world.createBody(tiltedFloor(c.tilt));
  const Vec3 normal = c.tilt * Vec3::UnitY();
  BodyDef def = cube(Vec3::Zero());
  def.shape = collision::Box{c.halfExtents};
  def.friction = kMu;
  def.orientation = c.tilt * Quat(Eigen::AngleAxisd(c.yaw, Vec3::UnitY()));
  def.position = c.tilt * Vec3(0.0, c.halfExtents.y(), 0.0);
  def.linearVelocity = c.speed * (c.tilt * Vec3(std::cos(c.direction), 0.0, std::sin(c.direction)));
  const BodyId id = world.createBody(def);
  const Vec3 start = world.body(id).position();
  const int steps = static_cast<int>(std::lround(seconds / c.dt));
  for (int i = 0; i < steps; ++i) world.step(c.dt);
  const Vec3 moved = world.body(id).position() - start;
  const Vec3 expected = pointMassSlide(normal, def.linearVelocity, settings.gravity,
                                       c.dt / settings.substeps, steps * c.dt);
  EXPECT_LT((moved - expected).norm(), 0.005 * expected.norm())
      << c.describe() << "\n  moved " << moved.transpose() << ", point mass "
      << expected.transpose();
  EXPECT_LT(world.body(id).linearVelocity().norm(), 1e-3) << c.describe() << ": still sliding";
}

TEST(FrictionCone, ASlideOnTheFloorEndsWhereThePointMassEndsInAnyDirection) {
  // 45 degrees is where a friction box (each tangent bounded on its own) is weakest: it let a
  // slide there feel sqrt(2) mu N and stop after 1.80 m instead of 2.54 m.
  for (double dt : {1.0 / 60.0, 1.0 / 120.0}) {
    for (double speed : {2.0, 5.0}) {
      for (double direction : {0.0, 30.0, 45.0, 100.0, 225.0, 300.0}) {
        for (double yaw : {0.0, 17.0, 45.0}) {
          expectSlideMatchesPointMass({Quat::Identity(), degrees(direction), degrees(yaw), speed,
                                       dt, Vec3::Constant(0.5)},
                                      2.0);
        }
      }
    }
  }
}

TEST(FrictionCone, ABoxWithUnequalSidesSlidesLikeThePointMassToo) {
  // Under an oblong box's corners the two tangent rows have different effective masses; a slide
  // must still be slowed against its slip, not steered sideways.
  for (double dt : {1.0 / 60.0, 1.0 / 240.0}) {
    for (double direction : {0.0, 45.0, 160.0}) {
      for (double yaw : {0.0, 30.0, 70.0}) {
        expectSlideMatchesPointMass({Quat::Identity(), degrees(direction), degrees(yaw), 4.0, dt,
                                     Vec3(0.6, 0.3, 0.4)},
                                    2.0);
      }
    }
  }
}

TEST(FrictionCone, ASlideOnATiltedFloorEndsWhereThePointMassEnds) {
  // Tilted 10 degrees about a horizontal diagonal, below atan(mu): from any launch the box
  // slows to a stop; uphill, downhill and across the fall line curve differently.
  const Quat tilt(Eigen::AngleAxisd(degrees(10.0), Vec3(1.0, 0.0, 1.0).normalized()));
  for (double dt : {1.0 / 60.0, 1.0 / 120.0}) {
    for (double direction : {0.0, 45.0, 90.0, 135.0, 200.0, 315.0}) {
      for (double yaw : {0.0, 25.0}) {
        expectSlideMatchesPointMass(
            {tilt, degrees(direction), degrees(yaw), 4.0, dt, Vec3::Constant(0.5)}, 4.0);
      }
    }
  }
}

// A cube resting on a floor tilted by `angle` about the horizontal diagonal (1, 0, 1): the fall
// line is at 45 degrees to both tangents of its contacts.
struct DiagonalSlope {
  World world;
  BodyId body;
  Quat tilt;
  explicit DiagonalSlope(double angle, double yaw = 0.0) {
    tilt = Quat(Eigen::AngleAxisd(angle, Vec3(1.0, 0.0, 1.0).normalized()));
    world.createBody(tiltedFloor(tilt));
    BodyDef def = cube(tilt * Vec3(0.0, 0.5, 0.0));
    def.friction = kMu;
    def.orientation = tilt * Quat(Eigen::AngleAxisd(yaw, Vec3::UnitY()));
    body = world.createBody(def);
  }
  void run(double seconds, double dt) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) world.step(dt);
  }
};

TEST(FrictionCone, ABoxOnADiagonalSlopeSticksBelowTheFrictionAngle) {
  // atan(0.5) = 26.57 degrees. A friction box would hold it up to atan(sqrt(2) 0.5) = 35.3.
  for (double dt : {1.0 / 60.0, 1.0 / 120.0}) {
    for (double yaw : {0.0, degrees(30.0)}) {
      DiagonalSlope slope(degrees(26.0), yaw);
      const Vec3 start = slope.world.body(slope.body).position();
      slope.run(10.0, dt);
      EXPECT_LT((slope.world.body(slope.body).position() - start).norm(), 1e-3)
          << "dt " << dt << ", yaw " << yaw;
    }
  }
}

TEST(FrictionCone, ABoxOnADiagonalSlopeSlidesDownTheFallLineAtTheCoulombAcceleration) {
  for (double angle : {degrees(27.5), degrees(32.0)}) {
    for (double dt : {1.0 / 60.0, 1.0 / 120.0}) {
      DiagonalSlope slope(angle, degrees(20.0));
      slope.run(1.0, dt);  // the contact settles
      const Vec3 v1 = slope.world.body(slope.body).linearVelocity();
      slope.run(3.0, dt);
      const Vec3 v2 = slope.world.body(slope.body).linearVelocity();
      const double expected = kG * (std::sin(angle) - kMu * std::cos(angle));
      EXPECT_NEAR((v2 - v1).norm() / 3.0 / expected, 1.0, 0.005)
          << "angle " << angle << ", dt " << dt;
      const Vec3 normal = slope.tilt * Vec3::UnitY();
      const Vec3 gravity(0.0, -kG, 0.0);
      const Vec3 fallLine = (gravity - gravity.dot(normal) * normal).normalized();
      EXPECT_GT((v2 - v1).normalized().dot(fallLine), 0.99999)
          << "angle " << angle << ", dt " << dt;
    }
  }
}

// Every stored point keeps its friction inside the cone: the next step warm starts from these
// impulses (re-projected onto its tangent basis when the normal turns), so an impulse outside
// the cone would be applied again before anything clamps it.
void expectStoredFrictionInsideTheCone(const World& world, const std::string& where) {
  for (const ManifoldMemory& m : world.contactCache().memories()) {
    const double mu = std::sqrt(world.body(world.bodyOf(m.ownerA)).friction() *
                                world.body(world.bodyOf(m.ownerB)).friction());
    for (const PointMemory& p : m.contacts()) {
      const double friction = std::hypot(p.tangentImpulse[0], p.tangentImpulse[1]);
      EXPECT_LE(friction, mu * p.normalImpulse * (1.0 + 1e-12) + 1e-15) << where;
    }
  }
}

TEST(FrictionCone, StoredFrictionImpulsesStayInsideTheCone) {
  {
    // A diagonal slide on the floor: the tangent impulse points between both tangents.
    World world;
    world.createBody(groundSlab(kMu));
    BodyDef def = cube(Vec3(0.0, 0.5, 0.0));
    def.linearVelocity = Vec3(3.0, 0.0, 3.0);
    world.createBody(def);
    for (int i = 0; i < 90; ++i) {
      world.step(1.0 / 60.0);
      expectStoredFrictionInsideTheCone(world, "floor, step " + std::to_string(i));
    }
  }
  {
    // A spinning ball skidding over a fixed ball: the normal, and with it the tangent basis the
    // friction is stored in, turns every step.
    World world;
    BodyDef hill = testing::ball(Vec3::Zero(), 2.0);
    hill.type = BodyType::Static;
    world.createBody(hill);
    BodyDef def = testing::ball(Vec3(0.3, 2.5, 0.2).normalized() * 2.5, 0.5);
    def.angularVelocity = Vec3(4.0, 0.0, -6.0);
    def.linearVelocity = Vec3(0.5, 0.0, 0.5);
    world.createBody(def);
    for (int i = 0; i < 60; ++i) {
      world.step(1.0 / 60.0);
      expectStoredFrictionInsideTheCone(world, "hill, step " + std::to_string(i));
    }
  }
}

}  // namespace
}  // namespace tumble
