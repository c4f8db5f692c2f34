// The format's size limits: each gives its own named error, and a file just inside them reads.
// Reading is linear in the file's length, so the large files here take a second or so; ctest
// stops a hung read (tests/scenes/CMakeLists.txt), no test here measures time.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/expect_error.h"
#include "tumble/scene.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

std::string sceneOf(const std::string& bodies) {
  return R"({"format": "tumble-scene/1", "bodies": [)" + bodies + "]}";
}

// `count` copies of `body`, comma-separated.
std::string repeated(const std::string& body, std::size_t count) {
  std::string out;
  out.reserve(count * (body.size() + 1));
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out += ',';
    out += body;
  }
  return out;
}

// Small bodies, each with its own name and place, as a generated file would hold them.
std::string namedSpheres(std::size_t count) {
  std::string out;
  out.reserve(count * 96);
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out += ",\n";
    const std::string n = std::to_string(i);
    out += R"({"name": "ball-)" + n + R"(", "shape": {"sphere": {"radius": 0.25}}, "position": [)" +
           std::to_string(i % 300) + ", " + std::to_string(i / 300 % 300) + ", " +
           std::to_string(i / 90000) + "]}";
  }
  return out;
}

TEST(SceneLimits, TheMostBodiesAFileMayHoldRead) {
  const Scene scene = parseScene(sceneOf(namedSpheres(kMaxSceneBodies)), "many.json");
  ASSERT_EQ(scene.bodies.size(), kMaxSceneBodies);
  EXPECT_EQ(scene.bodies.back().name, "ball-" + std::to_string(kMaxSceneBodies - 1));
  // body 9999 of layers of 300 x 300
  EXPECT_EQ(scene.bodies.back().position, Vec3(99.0, 33.0, 0.0));
}

TEST(SceneLimits, TheMostBodiesPiledOnOneSpotRead) {
  // The broadphase's slowest case: every body overlapping every other.
  const std::string body = R"({"shape": {"box": {"size": [1, 1, 1]}}})";
  EXPECT_EQ(parseScene(sceneOf(repeated(body, kMaxSceneBodies)), "pile.json").bodies.size(),
            kMaxSceneBodies);
}

// The longest scene toJson can write (the most bodies, every key, the longest names, numbers of
// 17 digits) still fits the size limit, so whatever it writes reads back.
TEST(SceneLimits, TheLongestSceneToJsonWritesReadsBack) {
  Scene scene;
  scene.name = std::string(kMaxSceneNameBytes, '"');  // each written as \"
  scene.description = std::string(kMaxSceneDescriptionBytes, '"');
  const double tiny = 1.2345678901234567e-300;
  const double far = -1234567.8901234567;
  const double part = 0.12345678901234567;
  for (std::size_t i = 0; i < kMaxSceneBodies; ++i) {
    BodyDef def;
    const std::string index = std::to_string(i);
    def.name = index + std::string(kMaxSceneNameBytes - index.size(), '"');
    def.type = BodyType::Kinematic;
    def.shape = collision::Box{Vec3(part, part, part)};
    def.density = tiny;
    def.position = Vec3(far, far, far);
    def.orientation = Quat(0.5, -0.5, 0.5, -0.5);
    def.linearVelocity = def.angularVelocity = Vec3(-tiny, -tiny, -tiny);
    def.friction = def.restitution = def.rollingResistance = def.spinningFriction = tiny;
    def.linearDamping = def.angularDamping = def.gravityScale = tiny;
    scene.bodies.push_back(def);
  }
  const std::string json = toJson(scene);
  EXPECT_LE(json.size(), kMaxSceneBytes);
  const Scene back = parseScene(json, "longest.json");
  ASSERT_EQ(back.bodies.size(), kMaxSceneBodies);
  EXPECT_EQ(back.bodies.back().name, scene.bodies.back().name);
  EXPECT_EQ(back.bodies.back().gravityScale, tiny);
}

TEST(SceneLimits, OneBodyMoreIsRefusedByName) {
  // Empty bodies, so that only the count can be what is refused: at the limit the first body's
  // missing shape is reported instead.
  const std::string empty = "{}";
  EXPECT_TRUE(throwsErrorMentioning(
      [&] { parseScene(sceneOf(repeated(empty, kMaxSceneBodies)), "s.json"); },
      {"s.json: bodies[0].shape: missing required key"}));
  EXPECT_TRUE(throwsErrorMentioning(
      [&] { parseScene(sceneOf(repeated(empty, kMaxSceneBodies + 1)), "s.json"); },
      {"s.json: bodies: more than 10000 bodies (the most a scene file may hold)"}));
}

TEST(SceneLimits, ManyEmptyBodiesAreRefusedQuickly) {
  // 200,000 bodies in 600 kB, which took nlohmann's callback parser 16 s to read: the count is
  // refused while the array is read.
  EXPECT_TRUE(throwsErrorMentioning([&] { parseScene(sceneOf(repeated("{}", 200'000)), "s.json"); },
                                    {"bodies: more than 10000 bodies"}));
}

TEST(SceneLimits, AnyOtherLongArrayIsReadInLinearTime) {
  // Not the bodies array, so no count applies; only the reader's type check refuses it.
  const std::string json =
      R"({"format": "tumble-scene/1", "world": {"gravity": [)" + repeated("{}", 1'000'000) + "]}}";
  EXPECT_TRUE(throwsErrorMentioning([&] { parseScene(json, "s.json"); },
                                    {"s.json: world.gravity: expected 3 numbers, got 1000000"}));
}

TEST(SceneLimits, TextAtTheSizeLimitReadsAndOneByteMoreIsRefused) {
  const std::string scene = sceneOf(namedSpheres(3));
  std::string padded = scene + std::string(kMaxSceneBytes - scene.size(), ' ');
  ASSERT_EQ(padded.size(), kMaxSceneBytes);
  EXPECT_EQ(parseScene(padded, "big.json").bodies.size(), 3u);
  padded += ' ';
  try {
    parseScene(padded, "big.json");
    FAIL() << "accepted " << padded.size() << " bytes";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.path(), "");
    EXPECT_STREQ(
        e.what(),
        "big.json: 16777217 bytes, more than the 16777216 bytes (16 MiB) a scene file may have");
  }
}

TEST(SceneLimits, AFileOverTheSizeLimitIsRefusedBeforeItIsRead) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "scene_too_big.json";
  {
    std::ofstream out(file, std::ios::binary);
    out << sceneOf("");
  }
  // Sparse: a 4 GiB file takes no disk space, and reading it whole would take 4 GiB of memory.
  std::filesystem::resize_file(file, std::uintmax_t{4} << 30);
  EXPECT_TRUE(
      throwsErrorMentioning([&] { loadScene(file); },
                            {file.string() + ": 4294967296 bytes, more than the 16777216 bytes"}));
  std::filesystem::remove(file);
}

TEST(SceneLimits, DeepNestingIsRefusedWherever) {
  // Under a key the reader would refuse anyway: the depth is checked while the text is read.
  const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
  EXPECT_TRUE(throwsErrorMentioning(
      [&] { parseScene(R"({"format": "tumble-scene/1", "junk": )" + deep + "}", "s.json"); },
      {"s.json: junk[0][0]", "nested more than 32 arrays and objects deep"}));
  EXPECT_TRUE(throwsErrorMentioning([&] { parseScene(deep, "s.json"); },
                                    {"s.json: [0][0]", "nested more than 32"}));
}

TEST(SceneLimits, ObjectsWithManyKeysAreReadInLinearTime) {
  std::string keys;
  for (int i = 0; i < 200'000; ++i) keys += "\"k" + std::to_string(i) + "\": 0, ";
  EXPECT_TRUE(throwsErrorMentioning(
      [&] { parseScene("{" + keys + R"("format": "tumble-scene/1"})", "s.json"); },
      {"s.json: k0: unknown key"}));
  EXPECT_TRUE(throwsErrorMentioning([&] { parseScene("{" + keys + R"("k199999": 1})", "s.json"); },
                                    {"s.json: k199999: duplicate key"}));
}

}  // namespace
}  // namespace tumble
