// buildWorld is all or nothing: a scene with one bad body throws, and no world comes back.

#include <gtest/gtest.h>

#include <optional>

#include "support/expect_error.h"
#include "tumble/scene.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

Scene fiveBodies() {
  Scene scene;
  scene.name = "five";
  for (int i = 0; i < 5; ++i) {
    BodyDef def;
    def.name = "body-" + std::to_string(i);
    def.shape = collision::Sphere{0.5};
    def.position = Vec3(double(i), 1.0, 0.0);
    scene.bodies.push_back(def);
  }
  return scene;
}

TEST(SceneBuild, BuildsEveryBodyInOrder) {
  const Scene scene = fiveBodies();
  const std::unique_ptr<World> world = buildWorld(scene);
  ASSERT_NE(world, nullptr);
  ASSERT_EQ(world->bodyCount(), 5u);
  const std::vector<BodyId> ids = world->bodyIds();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(world->body(ids[i]).name(), scene.bodies[i].name);
    EXPECT_EQ(world->body(ids[i]).position(), scene.bodies[i].position);
  }
}

TEST(SceneBuild, ABadFifthBodyYieldsNoWorld) {
  Scene scene = fiveBodies();
  scene.bodies[4].friction = -1.0;
  std::unique_ptr<World> world;
  EXPECT_TRUE(throwsErrorMentioning([&] { world = buildWorld(scene); },
                                    {"scene 'five'", "bodies[4]", "friction = -1", "body-4"}));
  EXPECT_EQ(world, nullptr);
}

TEST(SceneBuild, ABadFifthBodyInAFileYieldsNoScene) {
  std::string json = R"({"format": "tumble-scene/1", "bodies": [)";
  for (int i = 0; i < 4; ++i) json += R"({"shape": {"sphere": {"radius": 0.5}}}, )";
  json += R"({"shape": {"sphere": {"radius": 0.5}}, "mass": 1, "restitution": -0.1}]})";
  std::optional<Scene> scene;
  EXPECT_TRUE(throwsErrorMentioning([&] { scene = parseScene(json, "five.json"); },
                                    {"five.json: bodies[4]: restitution = -0.1"}));
  EXPECT_FALSE(scene.has_value());
}

TEST(SceneBuild, BadSettingsAreReportedAgainstTheWorld) {
  Scene scene = fiveBodies();
  scene.settings.iterations = 0;
  std::unique_ptr<World> world;
  EXPECT_TRUE(
      throwsErrorMentioning([&] { world = buildWorld(scene); }, {"world", "iterations = 0"}));
  EXPECT_EQ(world, nullptr);
}

TEST(SceneBuild, ThinShellOnABoxIsRejectedWithItsBody) {
  Scene scene = fiveBodies();
  scene.bodies[2].shape = collision::Box{};
  scene.bodies[2].massDistribution = MassDistribution::ThinShell;
  EXPECT_TRUE(throwsErrorMentioning([&] { buildWorld(scene); }, {"bodies[2]"}));
}

}  // namespace
}  // namespace tumble
