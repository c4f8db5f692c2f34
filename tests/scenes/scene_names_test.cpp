// Names are printed by messages, summaries and the CSV, so World refuses one that a terminal
// would obey rather than print, and toJson refuses what the reader would refuse; every refusal is
// a tumble::Error, never nlohmann's.

#include <gtest/gtest.h>

#include "support/expect_error.h"
#include "tumble/scene.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

BodyDef ballNamed(std::string name) {
  BodyDef def;
  def.name = std::move(name);
  def.shape = collision::Sphere{0.5};
  return def;
}

struct BadName {
  const char* label;
  std::string name;
  std::string message;  // what createBody's message must hold
};

void PrintTo(const BadName& c, std::ostream* out) { *out << c.label; }

const BadName kBadNames[] = {
    {"Escape", "\x1b[31mred",
     R"(name = "\u001B[31mred": must not contain control characters (U+001B at byte offset 0))"},
    {"Nul", std::string("a\0b", 3),
     R"(name = "a\u0000b": must not contain control characters (U+0000 at byte offset 1))"},
    {"Tab", "a\tb", "(U+0009 at byte offset 1)"},
    {"Delete", "a\x7f", "(U+007F at byte offset 1)"},
    {"C1Csi",
     "\xc2\x9b"
     "2J",
     R"(name = "\u009B2J": must not contain control characters (U+009B at byte offset 0))"},
    {"StrayByte", "caf\xe9",
     R"(name = "caf\xE9": must be valid UTF-8 (byte 0xE9 at byte offset 3 is not))"},
    {"Truncated", "\xe7\x90", "(byte 0xE7 at byte offset 0 is not)"},
    {"Overlong", "\xc0\xaf", "(byte 0xC0 at byte offset 0 is not)"},
    {"Surrogate", "\xed\xa0\x80", "(byte 0xED at byte offset 0 is not)"},
    {"AboveUnicode", "\xf4\x90\x80\x80", "(byte 0xF4 at byte offset 0 is not)"},
    {"TooLong", std::string(257, 'x'), "must be at most 256 bytes long, got 257"},
};

class BadBodyNames : public ::testing::TestWithParam<BadName> {};

TEST_P(BadBodyNames, AreRefusedByCreateBodyWhichChangesNothing) {
  World world;
  const BodyId kept = world.createBody(ballNamed("kept"));
  EXPECT_TRUE(throwsErrorMentioning([&] { world.createBody(ballNamed(GetParam().name)); },
                                    {GetParam().message}));
  EXPECT_EQ(world.bodyCount(), 1u);
  EXPECT_EQ(world.body(kept).name(), "kept");
}

TEST_P(BadBodyNames, AreRefusedByToJsonAsTumbleErrors) {
  Scene scene;
  scene.bodies = {ballNamed("fine"), ballNamed(GetParam().name)};
  EXPECT_TRUE(throwsErrorMentioning([&] { toJson(scene); }, {"bodies[1].name = "}));
  scene.bodies = {ballNamed("fine")};
  scene.name = GetParam().name;
  EXPECT_TRUE(throwsErrorMentioning([&] { toJson(scene); }, {"name = "}));
  EXPECT_TRUE(throwsErrorMentioning([&] { buildWorld(scene); }, {"scene: name: "}));
}

TEST_P(BadBodyNames, AreRefusedByBuildWorldWithAPrintableMessage) {
  Scene scene;
  scene.name = "named";
  scene.bodies = {ballNamed("fine"), ballNamed(GetParam().name)};
  try {
    buildWorld(scene);
    FAIL() << "built a world";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.path(), "bodies[1]");
    for (const char c : std::string(e.what())) {
      const auto byte = static_cast<unsigned char>(c);
      EXPECT_TRUE(byte >= 0x20 && byte < 0x7F) << "byte " << int(byte) << " in " << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BadBodyNames, BadBodyNames, ::testing::ValuesIn(kBadNames),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(BodyNames, UnicodeAndTheLongestAreAccepted) {
  World world;
  const std::string longest(256, 'x');
  for (const std::string& name : {std::string("Kugel \xc3\xa4 \xe7\x90\x83 \xf0\x9f\x8e\xb1"),
                                  longest, std::string("~ quotes \" and \\ backslashes")}) {
    const BodyId id = world.createBody(ballNamed(name));
    EXPECT_EQ(world.body(id).name(), name);
  }
}

TEST(BodyNames, TheApiAllowsDuplicatesButAFileDoesNot) {
  World world;
  world.createBody(ballNamed("twin"));
  world.createBody(ballNamed("twin"));
  EXPECT_EQ(world.bodyCount(), 2u);

  Scene scene;
  scene.bodies = {ballNamed("twin"), ballNamed(""), ballNamed(""), ballNamed("twin")};
  EXPECT_NE(buildWorld(scene), nullptr);
  EXPECT_TRUE(throwsErrorMentioning(
      [&] { toJson(scene); },
      {R"(bodies[3].name = "twin": already the name of bodies[0]; body names in a scene file must be unique)"}));
}

TEST(SceneText, ADescriptionMustBeUtf8WithoutControls) {
  Scene scene;
  scene.description = "line\xff";
  EXPECT_TRUE(throwsErrorMentioning([&] { toJson(scene); },
                                    {R"(description = "line\xFF": must be valid UTF-8)"}));
  scene.description = std::string(1025, 'd');
  EXPECT_TRUE(throwsErrorMentioning([&] { toJson(scene); }, {"must be at most 1024 bytes long"}));
}

TEST(SceneText, ToJsonRefusesMoreBodiesThanAFileMayHold) {
  Scene scene;
  scene.bodies.assign(kMaxSceneBodies + 1, ballNamed(""));
  EXPECT_TRUE(throwsErrorMentioning(
      [&] { toJson(scene); }, {"bodies = 10001: a scene file may hold at most 10000 bodies"}));
}

TEST(SceneText, UnicodeNamesRoundTrip) {
  Scene scene;
  scene.name = "sc\xc3\xa8ne";
  scene.description = "\xe2\x80\x9cquoted\xe2\x80\x9d, with a \\ too";
  scene.bodies = {ballNamed("\xe7\x90\x83"), ballNamed("\"q\"")};
  const Scene back = parseScene(toJson(scene), "round.json");
  EXPECT_EQ(back.name, scene.name);
  EXPECT_EQ(back.description, scene.description);
  ASSERT_EQ(back.bodies.size(), 2u);
  EXPECT_EQ(back.bodies[0].name, scene.bodies[0].name);
  EXPECT_EQ(back.bodies[1].name, scene.bodies[1].name);
}

}  // namespace
}  // namespace tumble
