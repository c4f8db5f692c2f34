// The scene catalogue: every entry builds, stays finite over its quick duration and meets its
// meter where it has a known answer; demos/scenes holds exactly the catalogue, written out.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "builtin_scenes.h"

namespace tumble {
namespace {

using catalog::SceneEntry;

const SceneEntry& entryNamed(const std::string& name) {
  const SceneEntry* entry = catalog::findScene(name);
  if (!entry) throw Error("no catalogue entry " + name);
  return *entry;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<catalog::BodyState> statesOf(const World& world) {
  std::vector<catalog::BodyState> states;
  for (const BodyId id : world.bodyIds()) {
    const Body& b = world.body(id);
    states.push_back({b.position(), b.orientation(), b.linearVelocity(), b.angularVelocity()});
  }
  return states;
}

TEST(SceneCatalog, NamesAreUniqueAndEveryEntrySaysWhatItIs) {
  std::set<std::string> names;
  for (const SceneEntry& entry : catalog::scenes()) {
    EXPECT_TRUE(names.insert(entry.name).second) << entry.name;
    EXPECT_FALSE(entry.description.empty()) << entry.name;
    EXPECT_GT(entry.quickDuration, 0.0) << entry.name;
    if (entry.makeMeter) {
      EXPECT_FALSE(entry.answer.empty()) << entry.name;
      EXPECT_GT(entry.tolerance, 0.0) << entry.name;
      EXPECT_GE(entry.peerTolerance, entry.tolerance) << entry.name;
    }
  }
  EXPECT_EQ(catalog::findScene("no_such_scene"), nullptr);
}

TEST(SceneCatalog, DirectoryHoldsExactlyTheCatalogue) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(TUMBLE_SCENES_DIR)) {
    if (entry.path().extension() == ".json") found.push_back(entry.path().stem().string());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> expected = testing::builtinSceneNames();
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(found, expected) << "tumble export-scenes demos/scenes writes the catalogue out";
}

class SceneEntries : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneEntries, FileIsTheCatalogueExported) {
  const Scene built = entryNamed(GetParam()).build();
  EXPECT_EQ(readFile(testing::builtinSceneFile(GetParam())), toJson(built))
      << "demos/scenes/" << GetParam()
      << ".json differs from the catalogue: run tumble export-scenes demos/scenes";
}

TEST_P(SceneEntries, BuildsAndStaysFiniteOverItsQuickDuration) {
  const SceneEntry& entry = entryNamed(GetParam());
  const Scene scene = entry.build();
  EXPECT_EQ(scene.name, entry.name);
  EXPECT_EQ(scene.description, entry.description);
  EXPECT_GT(scene.duration, 0.0);

  const std::unique_ptr<World> world = buildWorld(scene);
  ASSERT_NE(world, nullptr);
  ASSERT_EQ(world->bodyCount(), scene.bodies.size());
  const long steps = std::lround(entry.quickDuration / scene.dt);
  for (long i = 0; i < steps; ++i) world->step(scene.dt);
  EXPECT_NEAR(world->time(), entry.quickDuration, scene.dt);

  for (const BodyId id : world->bodyIds()) {
    const Body& b = world->body(id);
    EXPECT_TRUE(isFinite(b.position()) && isFinite(b.orientation()) &&
                isFinite(b.linearVelocity()) && isFinite(b.angularVelocity()))
        << entry.name << ": body " << b.name();
    EXPECT_NEAR(b.orientation().norm(), 1.0, 1e-12) << entry.name << ": body " << b.name();
  }
  EXPECT_TRUE(std::isfinite(world->kineticEnergy()));
}

// Over the scenes with a known answer only; the others are scenes to look at.
class MeteredSceneEntries : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> meteredSceneNames() {
  std::vector<std::string> names;
  for (const SceneEntry& entry : catalog::scenes())
    if (entry.makeMeter) names.push_back(entry.name);
  return names;
}

TEST_P(MeteredSceneEntries, MeetsItsMeter) {
  const SceneEntry& entry = entryNamed(GetParam());
  const Scene scene = entry.build();
  const std::unique_ptr<World> world = buildWorld(scene);
  const std::unique_ptr<catalog::Meter> meter =
      entry.makeMeter(catalog::toSpec(scene, entry.needs), scene.dt, entry.quickDuration);
  meter->observe(0.0, statesOf(*world));
  const long steps = std::lround(entry.quickDuration / scene.dt);
  for (long i = 1; i <= steps; ++i) {
    world->step(scene.dt);
    meter->observe(world->time(), statesOf(*world));
  }
  const catalog::Measurement result = meter->result();
  EXPECT_TRUE(std::isfinite(result.error));
  EXPECT_LE(result.error, entry.tolerance) << entry.name << ": " << result.errorName << " ["
                                           << result.errorUnit << "] against " << entry.answer;
}

// What peers are given: the same bodies, with the mass properties Tumble derives.
TEST_P(SceneEntries, EngineNeutralScenesBecomeSpecsOfTheSameBodies) {
  const SceneEntry& entry = entryNamed(GetParam());
  const Scene scene = entry.build();
  if (!catalog::engineNeutral(scene)) {
    EXPECT_THROW(catalog::toSpec(scene), Error);
    return;
  }
  const catalog::SceneSpec spec = catalog::toSpec(scene, entry.needs);
  const std::unique_ptr<World> world = buildWorld(scene);
  ASSERT_EQ(spec.bodies.size(), world->bodyCount());
  const std::vector<BodyId> ids = world->bodyIds();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Body& b = world->body(ids[i]);
    EXPECT_EQ(spec.bodies[i].name, b.name());
    EXPECT_EQ(spec.bodies[i].mass, b.mass()) << b.name();
    EXPECT_EQ(spec.bodies[i].position, b.position()) << b.name();
  }
}

INSTANTIATE_TEST_SUITE_P(SceneCatalog, SceneEntries,
                         ::testing::ValuesIn(testing::builtinSceneNames()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(SceneCatalog, MeteredSceneEntries,
                         ::testing::ValuesIn(meteredSceneNames()),
                         [](const auto& info) { return info.param; });

TEST(SceneCatalog, TheTutorialSceneIsTumbleOnly) {
  std::string why;
  EXPECT_FALSE(catalog::engineNeutral(entryNamed("tutorial").build(), &why));
  EXPECT_NE(why.find("integrator"), std::string::npos) << why;
}

}  // namespace
}  // namespace tumble
