// Bad input gets a tumble::Error that names the field and the value, and leaves the world exactly
// as it was.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "support/expect_error.h"
#include "tumble/body_def_fields.h"
#include "tumble/snapshot.h"
#include "tumble/world.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class BadInput : public ::testing::Test {
protected:
  BadInput() {
    BodyDef def;
    def.name = "crate";
    def.shape = collision::Box{Vec3(0.5, 1.0, 1.5)};
    def.linearVelocity = Vec3(1, 2, 3);
    def.angularVelocity = Vec3(0.1, 2.0, 0.3);
    crate = world.createBody(def);
    world.addForce(crate, Vec3(0.0, 5.0, 0.0));
    world.step(1.0 / 60.0);
    world.addTorque(crate, Vec3(1.0, 0.0, 0.0));
    before = stateHash(world);
  }

  // Runs `action`, expects an Error mentioning all `fragments`, and checks nothing changed.
  template <typename Action>
  void expectRejected(Action action, std::initializer_list<std::string> fragments) {
    EXPECT_TRUE(throwsErrorMentioning(action, fragments));
    EXPECT_EQ(stateHash(world), before);
  }

  BodyDef withShape(collision::Shape shape) {
    BodyDef def;
    def.shape = shape;
    return def;
  }

  World world;
  BodyId crate;
  std::uint64_t before = 0;
};

TEST_F(BadInput, ShapeSizes) {
  expectRejected([&] { world.createBody(withShape(collision::Sphere{0.0})); },
                 {"shape.sphere.radius", "0"});
  expectRejected([&] { world.createBody(withShape(collision::Sphere{-1.0})); },
                 {"shape.sphere.radius", "-1"});
  expectRejected([&] { world.createBody(withShape(collision::Sphere{kNaN})); },
                 {"shape.sphere.radius", "nan"});
  expectRejected([&] { world.createBody(withShape(collision::Box{Vec3(1, kInf, 1)})); },
                 {"shape.box.half_extents[1]", "inf"});
  expectRejected([&] { world.createBody(withShape(collision::Box{Vec3(1, 1, -0.5)})); },
                 {"shape.box.half_extents[2]", "-0.5"});
  expectRejected(
      [&] {
        world.createBody(withShape(collision::Cone{0.5, 0.0}));
      },
      {"shape.cone.height", "0"});
  expectRejected(
      [&] {
        world.createBody(withShape(collision::Cone{kNaN, 1.0}));
      },
      {"shape.cone.radius", "nan"});
}

TEST_F(BadInput, MassAndDensity) {
  for (double bad : {0.0, -2.0, kNaN, kInf}) {
    BodyDef def;
    def.mass = bad;
    expectRejected([&] { world.createBody(def); }, {"mass"});
    BodyDef dense;
    dense.density = bad;
    expectRejected([&] { world.createBody(dense); }, {"density"});
  }
  BodyDef both;
  both.mass = 1.0;
  both.density = 1000.0;
  expectRejected([&] { world.createBody(both); }, {"mass", "density"});
  BodyDef shell;
  shell.shape = collision::Sphere{0.5};
  shell.massDistribution = MassDistribution::ThinShell;
  shell.density = 10.0;
  expectRejected([&] { world.createBody(shell); }, {"density", "thin shell"});
  BodyDef hollowBox;
  hollowBox.massDistribution = MassDistribution::ThinShell;
  expectRejected([&] { world.createBody(hollowBox); }, {"mass_distribution", "box"});
  BodyDef customInertia;
  customInertia.massProperties = MassProperties{1.0, Vec3(1.0, kNaN, 1.0)};
  expectRejected([&] { world.createBody(customInertia); }, {"principal_inertia[1]", "nan"});
}

TEST_F(BadInput, BodyStateFields) {
  BodyDef def;
  def.position = Vec3(0, kNaN, 0);
  expectRejected([&] { world.createBody(def); }, {"position", "nan"});
  def = BodyDef{};
  def.orientation = Quat(2.0, 0.0, 0.0, 0.0);
  expectRejected([&] { world.createBody(def); }, {"orientation", "norm 2"});
  def = BodyDef{};
  def.linearVelocity = Vec3(kInf, 0, 0);
  expectRejected([&] { world.createBody(def); }, {"linear_velocity", "inf"});
  def = BodyDef{};
  def.angularVelocity = Vec3(0, 0, kNaN);
  expectRejected([&] { world.createBody(def); }, {"angular_velocity"});
  def = BodyDef{};
  def.linearDamping = -0.1;
  expectRejected([&] { world.createBody(def); }, {"linear_damping", "-0.1"});
  def = BodyDef{};
  def.restitution = 1.5;
  expectRejected([&] { world.createBody(def); }, {"restitution", "1.5"});
  def = BodyDef{};
  def.friction = kNaN;
  expectRejected([&] { world.createBody(def); }, {"friction"});
  def = BodyDef{};
  def.rollingResistance = -0.01;
  expectRejected([&] { world.createBody(def); }, {"rolling_resistance", "-0.01"});
  def = BodyDef{};
  def.spinningFriction = kInf;
  expectRejected([&] { world.createBody(def); }, {"spinning_friction", "inf"});
}

// validate(BodyDef) is what createBody checks, without a world: the same refusals, word for word,
// for every field of kBodyDefFields and for the rules beside the table.
TEST_F(BadInput, ValidateBodyDefSaysWhatCreateBodySays) {
  std::vector<BodyDef> bad;
  forEachField(kBodyDefFields, [&](const auto& field) {
    BodyDef def;
    field.of(def) = kNaN;
    bad.push_back(def);
  });
  bad.push_back(BodyDef{});
  bad.back().position = Vec3(0, kInf, 0);
  bad.push_back(BodyDef{});
  bad.back().mass = 1.0;
  bad.back().density = 2.0;
  bad.push_back(withShape(collision::Sphere{-1.0}));
  for (const BodyDef& def : bad) {
    std::string fromValidate, fromCreate;
    try {
      validate(def);
    } catch (const Error& e) {
      fromValidate = e.what();
    }
    try {
      world.createBody(def);
    } catch (const Error& e) {
      fromCreate = e.what();
    }
    EXPECT_FALSE(fromValidate.empty());
    EXPECT_EQ(fromValidate, fromCreate);
  }
  EXPECT_EQ(stateHash(world), before);
  EXPECT_NO_THROW(validate(BodyDef{}));
}

TEST_F(BadInput, NonFiniteForcesTorquesAndImpulses) {
  const Vec3 bad(0.0, kNaN, 0.0);
  const Vec3 p = world.body(crate).position();
  expectRejected([&] { world.addForce(crate, bad); }, {"force", "nan"});
  expectRejected([&] { world.addForceAtPosition(crate, bad, p); }, {"force"});
  expectRejected([&] { world.addForceAtPosition(crate, Vec3(1, 0, 0), Vec3(kInf, 0, 0)); },
                 {"position", "inf"});
  expectRejected([&] { world.addTorque(crate, bad); }, {"torque"});
  expectRejected([&] { world.applyLinearImpulse(crate, bad); }, {"impulse"});
  expectRejected([&] { world.applyImpulseAtPosition(crate, bad, p); }, {"impulse"});
  expectRejected([&] { world.applyAngularImpulse(crate, bad); }, {"angular_impulse"});
  expectRejected([&] { world.setLinearVelocity(crate, bad); }, {"linear_velocity"});
  expectRejected([&] { world.setPose(crate, Pose{p, Quat(0, 0, 0, 0)}); }, {"orientation"});
}

TEST_F(BadInput, TimeSteps) {
  for (double dt : {0.0, -1.0 / 60.0, kNaN, kInf, 10.0}) {
    expectRejected([&] { world.step(dt); }, {"dt"});
  }
}

TEST_F(BadInput, Settings) {
  WorldSettings settings;
  settings.substeps = 0;
  expectRejected([&] { world.setSettings(settings); }, {"substeps", "0"});
  settings = WorldSettings{};
  settings.gravity = Vec3(0, kNaN, 0);
  expectRejected([&] { world.setSettings(settings); }, {"gravity"});
  settings = WorldSettings{};
  settings.sleepTime = -1.0;
  expectRejected([&] { world.setSettings(settings); }, {"sleep_time"});
  settings = WorldSettings{};
  settings.sleepLinearSpeed = kNaN;
  expectRejected([&] { world.setSettings(settings); }, {"sleep_linear_speed"});
  for (int threads : {-1, collision::kMaxThreads + 1}) {
    settings = WorldSettings{};
    settings.threads = threads;
    expectRejected([&] { world.setSettings(settings); }, {"threads", std::to_string(threads)});
  }
  settings = WorldSettings{};
  settings.splittingAxes = SplittingAxes{0, 0, 1};
  expectRejected([&] { world.setSettings(settings); }, {"splitting_axes"});
  EXPECT_THROW(World{settings}, Error);
}

TEST_F(BadInput, UnknownOrDestroyedBodyId) {
  expectRejected([&] { world.body(BodyId{}); }, {"body id"});
  expectRejected([&] { world.addForce(BodyId{7, 1}, Vec3(1, 0, 0)); }, {"body id", "index 7"});
  const BodyId extra = world.createBody(BodyDef{});
  world.destroyBody(extra);
  before = stateHash(world);
  expectRejected([&] { world.addForce(extra, Vec3(1, 0, 0)); }, {"body id"});
  expectRejected([&] { world.destroyBody(extra); }, {"body id"});
}

TEST_F(BadInput, AStepThatWouldOverflowIsRefusedAndNamesTheBody) {
  // Finite inputs can still overflow: a huge but finite velocity and force sum to infinity.
  world.applyLinearImpulse(crate, Vec3(1.79e308, 0.0, 0.0));
  world.addForce(crate, Vec3(1.7e308, 0.0, 0.0));
  before = stateHash(world);
  expectRejected([&] { world.step(1.0 / 60.0); }, {"crate", "non-finite", "linear velocity"});
  // Without the force the velocity stays finite but carries the body out of the world in one
  // step: that is blamed as a speed, not as leaving, since it did not wander off but was thrown.
  world.clearForces(crate);
  before = stateHash(world);
  expectRejected([&] { world.step(kMaxTimeStep); },
                 {"crate", "beyond the world's bounds", "too large"});
  // The refused steps kept everything as it was; a sane velocity lets the world go on.
  world.setLinearVelocity(crate, Vec3::Zero());
  EXPECT_NO_THROW(world.step(1.0 / 60.0));
  EXPECT_TRUE(world.body(crate).linearVelocity().allFinite());
}

TEST_F(BadInput, AccumulatorsThatWouldOverflowAreRefused) {
  world.addForce(crate, Vec3(1e308, 0.0, 0.0));
  before = stateHash(world);
  expectRejected([&] { world.addForce(crate, Vec3(1e308, 0.0, 0.0)); }, {"force", "overflow"});
  world.applyLinearImpulse(crate, Vec3(0.0, 1e308, 0.0));  // 1 kg: the velocity is still finite
  before = stateHash(world);
  expectRejected([&] { world.applyLinearImpulse(crate, Vec3(0.0, 1e308, 0.0)); },
                 {"impulse", "overflow"});
}

}  // namespace
}  // namespace tumble
