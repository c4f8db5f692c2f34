// A bad scene file is rejected with a message naming the file, the JSON path and the reason.

#include <gtest/gtest.h>

#include <fstream>

#include "support/expect_error.h"
#include "tumble/scene.h"

namespace tumble {
namespace {

using testing::throwsErrorMentioning;

// A valid scene around `bodies` (the text of a JSON array's elements), with optional extra
// top-level members before it.
std::string sceneWith(const std::string& bodies, const std::string& extra = "") {
  return R"({"format": "tumble-scene/1", "name": "bad", )" + extra + R"("bodies": [)" + bodies +
         "]}";
}

const std::string kGoodBody = R"({"name": "ok", "shape": {"sphere": {"radius": 0.5}}})";
// Any number of these may share a scene: only names must be unique.
const std::string kUnnamedBody = R"({"shape": {"sphere": {"radius": 0.5}}})";

// A body named by the JSON string literal `name` (the text between the quotes).
std::string bodyNamed(const std::string& name) {
  return R"({"name": ")" + name + R"(", "shape": {"sphere": {"radius": 0.5}}})";
}

// `depth` arrays, one inside the other, around a 1.
std::string nestedArrays(std::size_t depth) {
  return std::string(depth, '[') + "1" + std::string(depth, ']');
}

struct BadScene {
  const char* name;  // the test's name
  std::string json;
  std::vector<std::string> fragments;  // besides the file name, which every message must carry
};

void PrintTo(const BadScene& c, std::ostream* out) { *out << c.name; }

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, NameTheFilePathAndReason) {
  const BadScene& c = GetParam();
  try {
    parseScene(c.json, "scenes/bad.json");
    FAIL() << "accepted: " << c.json;
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("scenes/bad.json: ", 0), 0u) << message;
    EXPECT_EQ(e.source(), "scenes/bad.json");
    for (const std::string& fragment : c.fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "message \"" << message << "\" does not mention \"" << fragment << "\"";
    }
  }
}

const std::string kThreeGood = kGoodBody + "," + kUnnamedBody + "," + kUnnamedBody + ",";

INSTANTIATE_TEST_SUITE_P(
    SceneErrors, SceneErrors,
    ::testing::Values(
        BadScene{"Empty", "", {"malformed JSON"}},
        BadScene{"MalformedWithLineAndColumn",
                 "{\n  \"format\": \"tumble-scene/1\",\n  \"name\": oops\n}",
                 {"malformed JSON", "line 3", "column"}},
        BadScene{"TrailingComma", sceneWith(kGoodBody + ","), {"malformed JSON", "line 1"}},
        // nlohmann takes a NUL for the end of the text; whatever followed it went unread.
        BadScene{"NulAfterTheValue",
                 sceneWith(kGoodBody) + std::string("\0\"trailing\"", 11),
                 {"malformed JSON: NUL byte at line 1, column 110 (byte offset 109)"}},
        BadScene{"NulInsideTheValue",
                 "{\"format\": \"tumble-scene/1\",\n" + std::string("\0", 1) + "\"bodies\": []}",
                 {"malformed JSON: NUL byte at line 2, column 1 (byte offset 29)"}},
        BadScene{"GarbageAfterTheValue",
                 sceneWith(kGoodBody) + "\n  x",
                 {"malformed JSON", "line 2, column 3", "expected end of input"}},
        BadScene{"SecondTopLevelValue",
                 sceneWith(kGoodBody) + " {}",
                 {"malformed JSON", "line 1", "expected end of input"}},
        BadScene{"NotUtf8",
                 sceneWith(bodyNamed("caf\xe9")),
                 {"malformed JSON", "ill-formed UTF-8", "caf\\xE9"}},
        BadScene{"TooDeep",
                 R"({"format": "tumble-scene/1", "world": {"gravity": )" + nestedArrays(31) + "}}",
                 {"world.gravity[0][0]", "[0][0]: nested more than 32 arrays and objects deep"}},
        BadScene{"NumberTooLarge",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1e400}}})"),
                 {"malformed JSON", "1e400"}},
        BadScene{"NotAnObject", "[1, 2]", {"expected an object, got array"}},
        BadScene{"MissingFormat", R"({"name": "x"})", {"format: missing required key"}},
        BadScene{"WrongFormat", R"({"format": "tumble-scene/2"})", {"format: unsupported format"}},
        BadScene{"FormatNotAString", R"({"format": 1})", {"format: expected a string, got number"}},
        BadScene{"UnknownTopLevelKey",
                 sceneWith(kGoodBody, R"("colour": "red", )"),
                 {"colour: unknown key", "expected one of"}},
        BadScene{"BodiesNotAnArray",
                 R"({"format": "tumble-scene/1", "bodies": {}})",
                 {"bodies: expected an array, got object"}},
        BadScene{"UnknownBodyKey",
                 sceneWith(kGoodBody + R"(, {"colour": 1, "shape": {"sphere": {"radius": 1}}})"),
                 {"bodies[1].colour: unknown key"}},
        BadScene{"MissingShape",
                 sceneWith(R"({"name": "a"})"),
                 {"bodies[0].shape: missing required key"}},
        BadScene{"UnknownShape",
                 sceneWith(R"({"shape": {"cylinder": {"radius": 1}}})"),
                 {"bodies[0].shape.cylinder: unknown shape \"cylinder\""}},
        BadScene{"TwoShapes",
                 sceneWith(
                     R"({"shape": {"sphere": {"radius": 1}, "cone": {"radius": 1, "height": 1}}})"),
                 {"bodies[0].shape: needs exactly one of sphere, box, cone"}},
        BadScene{"NoShape", sceneWith(R"({"shape": {}})"), {"bodies[0].shape: needs exactly one"}},
        BadScene{"ShapeNotAnObject",
                 sceneWith(R"({"shape": "box"})"),
                 {"bodies[0].shape: expected an object, got string"}},
        BadScene{"BoxWithSizeAndHalfExtents",
                 sceneWith(R"({"shape": {"box": {"half_extents": [1, 1, 1], "size": [2, 2, 2]}}})"),
                 {"bodies[0].shape.box.size: give exactly one of half_extents and size"}},
        BadScene{"BoxWithNeither",
                 sceneWith(R"({"shape": {"box": {}}})"),
                 {"bodies[0].shape.box: missing required key: half_extents or size"}},
        BadScene{"NegativeHalfExtent",
                 sceneWith(kThreeGood + R"({"shape": {"box": {"half_extents": [1, -1, 1]}}})"),
                 {"bodies[3].shape.box.half_extents[1]: must be greater than zero, got -1"}},
        BadScene{"ZeroSize",
                 sceneWith(R"({"shape": {"box": {"size": [1, 1, 0]}}})"),
                 {"bodies[0].shape.box.size[2]: must be greater than zero, got 0"}},
        BadScene{"ZeroRadius",
                 sceneWith(R"({"shape": {"sphere": {"radius": 0}}})"),
                 {"bodies[0].shape.sphere.radius: must be greater than zero, got 0"}},
        BadScene{"NegativeConeHeight",
                 sceneWith(R"({"shape": {"cone": {"radius": 1, "height": -2}}})"),
                 {"bodies[0].shape.cone.height: must be greater than zero, got -2"}},
        BadScene{"MissingConeRadius",
                 sceneWith(R"({"shape": {"cone": {"height": 2}}})"),
                 {"bodies[0].shape.cone.radius: missing required key"}},
        BadScene{"HollowNotABoolean",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1, "hollow": 1}}})"),
                 {"bodies[0].shape.sphere.hollow: expected true or false, got number"}},
        BadScene{"HollowBox",
                 sceneWith(R"({"shape": {"box": {"size": [1, 1, 1], "hollow": true}}})"),
                 {"bodies[0].shape.box.hollow: unknown key"}},
        BadScene{"MassNotANumber",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "mass": "heavy"})"),
                 {"bodies[0].mass: expected a number, got string"}},
        BadScene{"NegativeMass",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "mass": -1})"),
                 {"bodies[0].mass: must be greater than zero, got -1"}},
        BadScene{"MassAndDensity",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "mass": 1, "density": 2})"),
                 {"bodies[0].density: give at most one of mass and density"}},
        BadScene{"PositionTooShort",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "position": [1, 2]})"),
                 {"bodies[0].position: expected 3 numbers, got 2"}},
        BadScene{"PositionElementNotANumber",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "position": [1, null, 3]})"),
                 {"bodies[0].position[1]: expected a number, got null"}},
        BadScene{
            "NonUnitQuaternion",
            sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "orientation": [1, 0, 0.01, 0]})"),
            {"bodies[0].orientation: must be a unit quaternion", "norm"}},
        BadScene{"QuaternionOfThree",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "orientation": [1, 0, 0]})"),
                 {"bodies[0].orientation: expected 4 numbers, got 3"}},
        BadScene{"UnknownBodyType",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "type": "ghost"})"),
                 {"bodies[0].type: unknown body type \"ghost\"", "dynamic, static, kinematic"}},
        BadScene{"NameNotAString",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "name": 7})"),
                 {"bodies[0].name: expected a string, got number"}},
        BadScene{"NameWithEscapeSequence",
                 sceneWith(kGoodBody + "," + bodyNamed(R"(\u001b[2Jred)")),
                 {"bodies[1].name: must not contain control characters (U+001B at byte offset 0), "
                  "got \"\\u001B[2Jred\""}},
        BadScene{"NameWithNul",
                 sceneWith(bodyNamed(R"(a\u0000b)")),
                 {"bodies[0].name: must not contain control characters (U+0000 at byte offset 1)"}},
        BadScene{"NameWithNewline",
                 sceneWith(bodyNamed(R"(a\nb)")),
                 {"bodies[0].name: must not contain control characters (U+000A at byte offset 1)"}},
        BadScene{"NameWithDelete",
                 sceneWith(bodyNamed(R"(ab\u007f)")),
                 {"bodies[0].name: must not contain control characters (U+007F at byte offset 2)"}},
        BadScene{"NameWithC1Control",
                 sceneWith(bodyNamed(R"(\u009b31m)")),
                 {"bodies[0].name: must not contain control characters (U+009B at byte offset 0)",
                  "\\u009B31m"}},
        BadScene{"NameTooLong",
                 sceneWith(bodyNamed(std::string(257, 'n'))),
                 {"bodies[0].name: must be at most 256 bytes long, got 257", "nnn\"..."}},
        BadScene{"SceneNameWithControl",
                 R"({"format": "tumble-scene/1", "name": "x\u0007"})",
                 {"name: must not contain control characters (U+0007 at byte offset 1)"}},
        BadScene{"DescriptionWithControl",
                 R"({"format": "tumble-scene/1", "description": "one\ntwo"})",
                 {"description: must not contain control characters (U+000A at byte offset 3)"}},
        BadScene{"DescriptionTooLong",
                 R"({"format": "tumble-scene/1", "description": ")" + std::string(1025, 'd') +
                     "\"}",
                 {"description: must be at most 1024 bytes long, got 1025"}},
        BadScene{"DuplicateBodyName",
                 sceneWith(bodyNamed("a") + "," + kUnnamedBody + "," + bodyNamed("b") + "," +
                           bodyNamed("a")),
                 {"bodies[3].name: duplicate name \"a\", already given to bodies[0]"}},
        BadScene{"UnknownKeyWithEscapeSequence",
                 sceneWith(kGoodBody, R"("\u001b]0;x\u0007": 1, )"),
                 {"\\u001B]0;x\\u0007: unknown key"}},
        BadScene{"UnknownShapeWithEscapeSequence",
                 sceneWith(R"({"shape": {"\u009b2J": {}}})"),
                 {"bodies[0].shape.\\u009B2J: unknown shape \"\\u009B2J\""}},
        BadScene{"UnknownBodyTypeWithEscapeSequence",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "type": "\u001b[5m"})"),
                 {"bodies[0].type: unknown body type \"\\u001B[5m\""}},
        BadScene{"UnknownIntegrator",
                 sceneWith(kGoodBody, R"("world": {"integrator": "rk4"}, )"),
                 {"world.integrator: unknown integrator \"rk4\"", "symplectic2"}},
        BadScene{"UnknownSolver",
                 sceneWith(kGoodBody, R"("world": {"solver": "pgs"}, )"),
                 {"world.solver: unknown solver \"pgs\"", "soft_step"}},
        BadScene{"UnknownWorldKey",
                 sceneWith(kGoodBody, R"("world": {"gravity_y": -9.81}, )"),
                 {"world.gravity_y: unknown key"}},
        BadScene{"GravityNotAnArray",
                 sceneWith(kGoodBody, R"("world": {"gravity": -9.81}, )"),
                 {"world.gravity: expected an array of 3 numbers, got number"}},
        BadScene{"ZeroSubsteps",
                 sceneWith(kGoodBody, R"("world": {"substeps": 0}, )"),
                 {"world.substeps: must be a whole number from 1 to 1000, got 0"}},
        BadScene{"FractionalIterations",
                 sceneWith(kGoodBody, R"("world": {"iterations": 2.5}, )"),
                 {"world.iterations: expected a whole number, got number"}},
        BadScene{"HugeIterations",
                 sceneWith(kGoodBody, R"("world": {"iterations": 18446744073709551615}, )"),
                 {"world.iterations: must be a whole number from 1 to 1000"}},
        BadScene{"NegativeDt",
                 sceneWith(kGoodBody, R"("world": {"dt": -0.01}, )"),
                 {"world.dt: must be greater than zero, got -0.01"}},
        BadScene{"DtTooLong",
                 sceneWith(kGoodBody, R"("world": {"dt": 5}, )"),
                 {"world.dt: must be at most 1 s, got 5"}},
        BadScene{"ZeroDuration",
                 sceneWith(kGoodBody, R"("world": {"duration": 0}, )"),
                 {"world.duration: must be greater than zero, got 0"}},
        BadScene{"SleepingNotABoolean",
                 sceneWith(kGoodBody, R"("world": {"sleeping": "yes"}, )"),
                 {"world.sleeping: expected true or false, got string"}},
        BadScene{"NegativeContactHertz",
                 sceneWith(kGoodBody, R"("world": {"contact_hertz": -60}, )"),
                 {"world.contact_hertz: must be a finite number greater than zero, got -60"}},
        BadScene{"BaumgarteAboveOne",
                 sceneWith(kGoodBody, R"("world": {"baumgarte": 1.5}, )"),
                 {"world.baumgarte: must lie in [0, 1], got 1.5"}},
        BadScene{"RepeatedSplittingAxis",
                 sceneWith(kGoodBody, R"("world": {"splitting_axes": [0, 2, 0]}, )"),
                 {"world.splitting_axes: must be an ordering of 0, 1 and 2, each once"}},
        BadScene{"ThreadsAreNoSceneKey",
                 sceneWith(kGoodBody, R"("world": {"threads": 2}, )"),
                 {"world.threads: unknown key"}},
        BadScene{"DuplicateBodyKey",
                 sceneWith(kGoodBody +
                           R"(, {"shape": {"sphere": {"radius": 1}}, "mass": 1, "mass": 2})"),
                 {"bodies[1].mass: duplicate key"}},
        BadScene{"DuplicateNestedKey",
                 sceneWith(R"({"shape": {"box": {"size": [1, 1, 1], "size": [2, 2, 2]}}})"),
                 {"bodies[0].shape.box.size: duplicate key"}},
        BadScene{
            "DuplicateTopLevelKey",
            R"({"format": "tumble-scene/1", "world": {"dt": 0.01}, "world": {}, "bodies": []})",
            {"world: duplicate key"}},
        // What World itself rejects is reported against the body's path.
        BadScene{
            "NegativeFriction",
            sceneWith(
                kGoodBody + "," + kUnnamedBody +
                R"(, {"name": "crate", "shape": {"box": {"size": [1, 1, 1]}}, "friction": -0.5})"),
            {"bodies[2]: friction = -0.5", "zero or more", "crate"}},
        BadScene{"RestitutionAboveOne",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "restitution": 1.5})"),
                 {"bodies[0]: restitution = 1.5", "[0, 1]"}},
        BadScene{"NegativeDamping",
                 sceneWith(R"({"shape": {"sphere": {"radius": 1}}, "angular_damping": -1})"),
                 {"bodies[0]: angular_damping = -1"}}),
    [](const auto& info) { return std::string(info.param.name); });

// Whatever a file holds, the message is safe to print: no control character and no byte that is
// not UTF-8 reaches it raw, whichever check refuses the file.
TEST_P(SceneErrors, ArePrintable) {
  try {
    parseScene(GetParam().json, "scenes/bad.json");
  } catch (const SceneError& e) {
    for (const char c : std::string(e.what())) {
      const auto byte = static_cast<unsigned char>(c);
      EXPECT_FALSE(byte < 0x20 || byte == 0x7F)
          << "control byte " << int(byte) << " in " << e.what();
    }
    EXPECT_EQ(std::string(e.what()).find("\xC2\x9B"), std::string::npos) << "a raw C1 control";
    EXPECT_EQ(std::string(e.what()).find('\xE9'), std::string::npos) << "a raw non-UTF-8 byte";
  }
}

TEST(SceneErrors, UnnamedBodiesAndUnicodeNamesAreAccepted) {
  const Scene scene = parseScene(sceneWith(kUnnamedBody + "," + kUnnamedBody + "," +
                                           bodyNamed("Kugel \u00e4 \u7403") + "," +
                                           bodyNamed(std::string(256, 'n'))),
                                 "ok.json");
  ASSERT_EQ(scene.bodies.size(), 4u);
  EXPECT_EQ(scene.bodies[0].name, "");
  EXPECT_EQ(scene.bodies[1].name, "");
  EXPECT_EQ(scene.bodies[2].name, "Kugel \xC3\xA4 \xE7\x90\x83");
  EXPECT_EQ(scene.bodies[3].name, std::string(256, 'n'));
}

TEST(SceneErrors, NestingUpToTheLimitIsOnlyAWrongType) {
  // The top-level object and the gravity array count too: 32 in all, within the limit.
  try {
    parseScene(R"({"format": "tumble-scene/1", "world": {"gravity": )" + nestedArrays(30) + "}}",
               "deep.json");
    FAIL() << "accepted a nested gravity";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.path(), "world.gravity");
    EXPECT_EQ(e.reason(), "expected 3 numbers, got 1");
  }
}

TEST(SceneErrors, CarryTheirPartsSeparately) {
  try {
    parseScene(sceneWith(R"({"shape": {"sphere": {"radius": -2}}})"), "x.json");
    FAIL() << "accepted a negative radius";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.source(), "x.json");
    EXPECT_EQ(e.path(), "bodies[0].shape.sphere.radius");
    EXPECT_EQ(e.reason(), "must be greater than zero, got -2");
    EXPECT_STREQ(e.what(),
                 "x.json: bodies[0].shape.sphere.radius: must be greater than zero, got -2");
  }
}

TEST(SceneErrors, AreTumbleErrors) {
  EXPECT_TRUE(
      throwsErrorMentioning([] { parseScene("{", "a.json"); }, {"a.json", "malformed JSON"}));
}

TEST(SceneErrors, LoadNamesAMissingFile) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "no_such_scene.json";
  EXPECT_TRUE(throwsErrorMentioning([&] { loadScene(file); }, {file.string(), "no such file"}));
}

TEST(SceneErrors, LoadRejectsADirectory) {
  const std::filesystem::path dir = ::testing::TempDir();
  EXPECT_TRUE(throwsErrorMentioning([&] { loadScene(dir); }, {"not a regular file"}));
}

TEST(SceneErrors, LoadNamesTheFileAndThePath) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "scene_error_load.json";
  {
    std::ofstream out(file);
    out << sceneWith(kGoodBody + R"(, {"shape": {"box": {"half_extents": [1, 1, -3]}}})");
  }
  EXPECT_TRUE(throwsErrorMentioning([&] { loadScene(file); },
                                    {file.string() + ": bodies[1].shape.box.half_extents[2]",
                                     "must be greater than zero, got -3"}));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace tumble
