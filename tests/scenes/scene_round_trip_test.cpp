// A scene written with toJson reads back to the same Scene and builds a bit-identical world,
// before and after stepping.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "builtin_scenes.h"
#include "support/expect_error.h"
#include "tumble/snapshot.h"
#include "tumble/world_settings_fields.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

void expectSameBody(const BodyDef& a, const BodyDef& b, const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.shape.index(), b.shape.index());
  if (const auto* s = std::get_if<collision::Sphere>(&a.shape)) {
    EXPECT_EQ(s->radius, std::get<collision::Sphere>(b.shape).radius);
  } else if (const auto* box = std::get_if<collision::Box>(&a.shape)) {
    EXPECT_EQ(box->halfExtents, std::get<collision::Box>(b.shape).halfExtents);
  } else {
    const auto& c = std::get<collision::Cone>(a.shape);
    EXPECT_EQ(c.radius, std::get<collision::Cone>(b.shape).radius);
    EXPECT_EQ(c.height, std::get<collision::Cone>(b.shape).height);
  }
  EXPECT_EQ(a.massDistribution, b.massDistribution);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
  EXPECT_EQ(a.linearVelocity, b.linearVelocity);
  EXPECT_EQ(a.angularVelocity, b.angularVelocity);
  EXPECT_EQ(a.linearDamping, b.linearDamping);
  EXPECT_EQ(a.angularDamping, b.angularDamping);
  EXPECT_EQ(a.gravityScale, b.gravityScale);
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.restitution, b.restitution);
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.duration, b.duration);
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    if (field.stored != Stored::Never) {
      EXPECT_EQ(field.of(a.settings), field.of(b.settings)) << field.key;
    }
  });
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    expectSameBody(a.bodies[i], b.bodies[i], "bodies[" + std::to_string(i) + "]");
  }
}

void expectSameWorlds(const Scene& a, const Scene& b, int steps) {
  const auto worldA = buildWorld(a);
  const auto worldB = buildWorld(b);
  EXPECT_EQ(stateHash(*worldA), stateHash(*worldB));
  for (int i = 0; i < steps; ++i) {
    worldA->step(a.dt);
    worldB->step(b.dt);
  }
  EXPECT_EQ(stateHash(*worldA), stateHash(*worldB));
}

// Every field away from its default, and numbers that only survive with all 17 digits.
Scene everythingScene() {
  Scene scene;
  scene.name = "everything";
  scene.description = "all keys, \"quoted\", with a \\ backslash and \u00e9";
  scene.settings.gravity = Vec3(0.1, -9.80665, 1.0 / 3.0);
  scene.settings.substeps = 6;
  scene.settings.iterations = 3;
  scene.settings.angularIntegrator = AngularIntegrator::ImplicitGyroscopic;
  scene.settings.rotationUpdate = RotationUpdate::Tutorial;
  scene.settings.dampingModel = DampingModel::PerFrame;
  scene.settings.contactSolver = ContactSolver::SequentialImpulse;
  scene.dt = 1.0 / 240.0;
  scene.duration = 2.5;

  BodyDef ground;
  ground.name = "ground";
  ground.type = BodyType::Static;
  ground.shape = collision::Box{Vec3(20.0, 0.5, 20.0)};
  ground.position = Vec3(0.0, -0.5, 0.0);
  scene.bodies.push_back(ground);

  BodyDef shell;
  shell.name = "shell";
  shell.shape = collision::Sphere{0.3};
  shell.massDistribution = MassDistribution::ThinShell;
  shell.mass = 0.7;
  shell.position = Vec3(1.0 / 7.0, 2.0, -0.1);
  shell.linearVelocity = Vec3(0.2, -0.0, -1e-17);
  shell.angularVelocity = Vec3(3.0, -2.0, 1.0 / 9.0);
  shell.friction = 0.8;
  shell.restitution = 0.35;
  shell.linearDamping = 0.05;
  shell.angularDamping = 0.01;
  shell.gravityScale = 0.5;
  scene.bodies.push_back(shell);

  BodyDef cone;
  cone.name = "cone, with a comma";
  cone.shape = collision::Cone{0.4, 1.1};
  cone.density = 750.0;
  cone.orientation = Quat(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()));
  cone.position = Vec3(-2.0, 1.0, 0.5);
  cone.angularVelocity = Vec3(0.0, 4.0, 0.0);
  scene.bodies.push_back(cone);

  BodyDef platform;
  platform.name = "platform";
  platform.type = BodyType::Kinematic;
  platform.shape = collision::Box{Vec3(1.0, 0.1, 0.7)};
  platform.linearVelocity = Vec3(0.5, 0.0, 0.0);
  scene.bodies.push_back(platform);
  return scene;
}

TEST(SceneRoundTrip, EveryFieldSurvives) {
  const Scene original = everythingScene();
  const Scene back = parseScene(toJson(original), "everything.json");
  expectSameScene(original, back);
  EXPECT_TRUE(std::signbit(back.bodies[1].linearVelocity.y())) << "-0.0 stays negative";
  expectSameWorlds(original, back, 30);
}

TEST(SceneRoundTrip, WritingIsStable) {
  const std::string once = toJson(everythingScene());
  EXPECT_EQ(toJson(parseScene(once, "once.json")), once);
}

class SceneRoundTripBuiltin : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneRoundTripBuiltin, ReadsBackToTheSameWorld) {
  const Scene loaded = testing::loadBuiltinScene(GetParam());
  const Scene back = parseScene(toJson(loaded), "copy.json");
  expectSameScene(loaded, back);
  expectSameWorlds(loaded, back, 20);
}

INSTANTIATE_TEST_SUITE_P(SceneRoundTrip, SceneRoundTripBuiltin,
                         ::testing::ValuesIn(testing::builtinSceneNames()),
                         [](const auto& info) { return info.param; });

TEST(SceneRoundTrip, SaveAndLoadThroughAFile) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "scene_round_trip.json";
  const Scene original = everythingScene();
  saveScene(original, file);
  expectSameScene(original, loadScene(file));
  std::filesystem::remove(file);
}

TEST(SceneRoundTrip, RefusesWhatTheFormatCannotSay) {
  Scene scene = everythingScene();
  scene.bodies[1].mass.reset();
  scene.bodies[1].massProperties = MassProperties{2.0, Vec3(1.0, 1.0, 1.0)};
  EXPECT_TRUE(throwsErrorMentioning([&] { toJson(scene); }, {"bodies[1].mass_properties"}));
}

// Settings a scene writes only when they differ from their defaults come back as well; the
// thread count is how a process runs the world, so it is not saved.
TEST(SceneRoundTrip, EveryStoredSettingComesBack) {
  Scene tuned = everythingScene();
  WorldSettings& s = tuned.settings;
  s.splittingAxes = SplittingAxes{2, 0, 1};
  s.relaxIterations = 4;
  s.contactHertz = 45.0;
  s.contactDampingRatio = 0.7;
  s.maxPushVelocity = 1.5;
  s.baumgarte = 0.3;
  s.linearSlop = 0.01;
  s.restitutionThreshold = 0.25;
  s.sleeping = true;
  s.sleepLinearSpeed = 0.02;
  s.sleepAngularSpeed = 0.04;
  s.sleepTime = 1.25;
  s.threads = 3;
  const Scene back = parseScene(toJson(tuned), "tuned");
  expectSameScene(tuned, back);
  EXPECT_EQ(back.settings.threads, WorldSettings{}.threads);
  expectSameWorlds(tuned, back, 20);
  // A default is left out, so that a plain scene's file stays as short as it was.
  EXPECT_EQ(toJson(everythingScene()).find("contact_hertz"), std::string::npos);
}

TEST(SceneRoundTrip, SaveLeavesNoFileWhenTheSceneCannotBeWritten) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "scene_unsaved.json";
  std::filesystem::remove(file);
  Scene scene = everythingScene();
  scene.bodies[1].mass.reset();
  scene.bodies[1].massProperties = MassProperties{2.0, Vec3(1.0, 1.0, 1.0)};
  EXPECT_THROW(saveScene(scene, file), Error);
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
}  // namespace tumble
