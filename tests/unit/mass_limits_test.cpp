// Masses, densities and moments whose inverses or products would leave the range of a double are
// refused when the body is made, naming the field, instead of bricking every later step.

#include <gtest/gtest.h>

#include <cstdint>

#include "support/bodies.h"
#include "support/expect_error.h"
#include "tumble/mass_properties.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

class MassLimits : public ::testing::Test {
protected:
  MassLimits() {
    world.createBody(testing::groundSlab());
    before = stateHash(world);
  }

  void expectRefused(const BodyDef& def, std::initializer_list<std::string> fragments) {
    EXPECT_TRUE(throwsErrorMentioning([&] { world.createBody(def); }, fragments));
    EXPECT_EQ(stateHash(world), before);
  }

  static BodyDef sphere(double radius) {
    BodyDef def;
    def.shape = collision::Sphere{radius};
    return def;
  }

  World world;
  std::uint64_t before = 0;
};

TEST_F(MassLimits, MassesWhoseInverseOrImpulseOverflowAreRefused) {
  BodyDef def = sphere(0.5);
  def.mass = 5e-309;  // 1 / m is infinite
  expectRefused(def, {"mass", "5e-309", "outside the accepted"});
  def.mass = 1e308;  // lands with an impulse beyond the largest double
  expectRefused(def, {"mass", "1e+308"});
  def.mass = kMinMass / 2.0;
  expectRefused(def, {"mass"});
  def.mass = kMaxMass * 2.0;
  expectRefused(def, {"mass"});
}

TEST_F(MassLimits, ADensityIsBlamedForTheMassItGives) {
  BodyDef def = sphere(0.5);
  def.density = 1e-320;
  expectRefused(def, {"density", "gives a mass"});
  def = sphere(1e-70);
  def.density = 1.0;  // 4e-210 kg
  expectRefused(def, {"density = 1", "gives a mass"});
  def = BodyDef{};
  def.shape = collision::Box{Vec3::Constant(collision::kMaxShapeSize)};
  def.density = 1e10;  // 8e25 kg
  expectRefused(def, {"density", "gives a mass"});
}

TEST_F(MassLimits, MomentsOutsideTheRangeAreRefused) {
  BodyDef def;
  def.shape = collision::Box{Vec3::Constant(1e5)};
  def.mass = 1e300;  // its moments overflow
  expectRefused(def, {"mass"});
  def = sphere(1e-20);
  def.mass = 1e-6;  // 4e-46 kg m^2: the inverse is past the accepted range
  expectRefused(def, {"mass", "principal moment"});
  def = sphere(0.5);
  def.massProperties = MassProperties{1.0, Vec3(1e-45, 1e-45, 1e-45)};
  expectRefused(def, {"mass_properties.principal_inertia[0]", "outside the accepted"});
  def.massProperties = MassProperties{1.0, Vec3(1e31, 1e31, 1e31)};
  expectRefused(def, {"mass_properties.principal_inertia[0]"});
  def.massProperties = MassProperties{1e-300, Vec3::Ones()};
  expectRefused(def, {"mass_properties.mass"});
}

// The accepted extremes must simulate: the heaviest body lands on the floor and on the lightest,
// and nothing is ever refused or turns non-finite.
TEST_F(MassLimits, TheExtremesThatAreAcceptedKeepStepping) {
  BodyDef heavy = testing::cube(Vec3(0.0, 3.0, 0.0), 0.5, kMaxMass);
  BodyDef light = testing::ball(Vec3(3.0, 1.0, 0.0), 0.01, kMinMass * 10.0);
  BodyDef underHeavy = testing::ball(Vec3(-3.0, 0.011, 0.0), 0.01, kMinMass * 10.0);
  BodyDef crusher = testing::cube(Vec3(-3.0, 2.0, 0.0), 0.5, kMaxMass);
  const BodyId ids[] = {world.createBody(heavy), world.createBody(light),
                        world.createBody(underHeavy), world.createBody(crusher)};
  for (int i = 0; i < 180; ++i) {
    ASSERT_NO_THROW(world.step(1.0 / 60.0)) << "step " << i;
  }
  for (const BodyId id : ids) {
    const Body& b = world.body(id);
    EXPECT_TRUE(b.position().allFinite() && b.linearVelocity().allFinite() &&
                b.angularVelocity().allFinite());
  }
  // The heavy cube came to rest on the floor rather than through it.
  EXPECT_NEAR(world.body(ids[0]).position().y(), 0.5, 0.05);
  EXPECT_GT(world.body(ids[1]).position().y(), 0.0);
}

}  // namespace
}  // namespace tumble
