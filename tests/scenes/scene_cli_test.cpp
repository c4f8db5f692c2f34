// The `tumble` executable end to end: its CSV reads back to exactly the state of a world stepped
// here from the same scene, and bad input ends with status 2 and a message, never a crash. Hostile
// input (outputs aimed at inputs, writes that fail, names holding escape sequences) ends with a
// message naming what happened, and no file the run reads is changed.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "builtin_scenes.h"
#include "settings_table.h"

namespace tumble {
namespace {

struct Result {
  int status;
  std::string out, err;
};

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// ctest runs tests as separate processes side by side: each gets files of its own.
std::filesystem::path tempFile(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) /
         ("tumble_cli_" + std::to_string(getpid()) + "_" + name);
}

// Runs the CLI with stdout and stderr sent to files (so stderr is not a terminal); `prefix` goes
// in front of the command, for environment variables or a shell's `exec`.
Result runCli(const std::string& arguments, const std::string& prefix = "") {
  const std::filesystem::path out = tempFile("stdout.txt"), err = tempFile("stderr.txt");
  const std::string command = prefix + " '" + TUMBLE_CLI + "' " + arguments + " >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  const int raw = std::system(command.c_str());
  Result result{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFile(out), readFile(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

double parseDouble(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "not a number: " << text;
  return value;
}

// The 13 numbers a CSV row holds after step, time and body.
std::vector<double> stateOf(const Body& b) {
  const Vec3& x = b.position();
  const Quat& q = b.orientation();
  const Vec3& v = b.linearVelocity();
  const Vec3& w = b.angularVelocity();
  return {x.x(), x.y(), x.z(), q.w(), q.x(), q.y(), q.z(),
          v.x(), v.y(), v.z(), w.x(), w.y(), w.z()};
}

class SceneCliCsv : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneCliCsv, MatchesTheWorldToFullPrecision) {
  const std::string name = GetParam();
  const std::filesystem::path csv = tempFile(name + ".csv");
  constexpr int kSteps = 23, kEvery = 5;
  const Result result = runCli("run " + name + " --steps " + std::to_string(kSteps) + " --every " +
                               std::to_string(kEvery) + " --csv '" + csv.string() + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err, "") << "nothing on stderr when it is not a terminal";
  EXPECT_NE(result.out.find("scene " + name), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("steps 23 of"), std::string::npos) << result.out;

  const std::vector<std::string> lines = splitLines(readFile(csv));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "step,time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz");

  const Scene scene = testing::loadBuiltinScene(name);
  const std::unique_ptr<World> world = buildWorld(scene);
  const std::vector<BodyId> ids = world->bodyIds();
  const std::vector<int> recorded = {0, 5, 10, 15, 20, 23};  // every 5th, and the last
  ASSERT_EQ(lines.size(), 1 + recorded.size() * ids.size());
  std::size_t row = 1;
  for (const int step : recorded) {
    while (world->stepCount() < std::uint64_t(step)) world->step(scene.dt);
    for (const BodyId id : ids) {
      const Body& b = world->body(id);
      const std::vector<std::string> fields = splitFields(lines[row++]);
      ASSERT_EQ(fields.size(), 16u) << lines[row - 1];
      EXPECT_EQ(fields[0], std::to_string(step));
      EXPECT_EQ(parseDouble(fields[1]), world->time());
      EXPECT_EQ(fields[2], b.name());
      const std::vector<double> expected = stateOf(b);
      for (std::size_t k = 0; k < expected.size(); ++k) {
        EXPECT_EQ(parseDouble(fields[3 + k]), expected[k])
            << "step " << step << ", body " << b.name() << ", column " << k + 3;
      }
    }
  }
  std::filesystem::remove(csv);
}

// Rotation under each integrator family, a stack, and a cone rolling.
INSTANTIATE_TEST_SUITE_P(SceneCli, SceneCliCsv,
                         ::testing::Values("dzhanibekov", "tutorial", "cone_roll", "tower"),
                         [](const auto& info) { return std::string(info.param); });

TEST(SceneCli, OverridesReachTheWorld) {
  const Result result =
      runCli("run dzhanibekov --seconds 0.5 --dt 0.01 --integrator symplectic4 --solver "
             "sequential_impulse --substeps 3 --iterations 4 --threads 2");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("steps 50 of 0.010000 s"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("integrator symplectic4, solver sequential_impulse, substeps 3, "
                            "iterations 4"),
            std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("local y axis reversals"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("(threads: 2)"), std::string::npos) << result.out;
}

TEST(SceneCli, RunsAPathToAnyJsonFile) {
  const Result result =
      runCli("run '" + testing::builtinSceneFile("bounce").string() + "' --steps 3");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("scene bounce"), std::string::npos);
}

TEST(SceneCli, ListsEveryBuiltinScene) {
  const Result result = runCli("list");
  ASSERT_EQ(result.status, 0) << result.err;
  for (const std::string& name : testing::builtinSceneNames()) {
    EXPECT_NE(result.out.find(name + " "), std::string::npos) << name;
  }
}

TEST(SceneCli, ExportScenesWritesTheCommittedFiles) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "exported_scenes";
  std::filesystem::remove_all(dir);
  const Result result = runCli("export-scenes '" + dir.string() + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  for (const std::string& name : testing::builtinSceneNames()) {
    EXPECT_EQ(readFile(dir / (name + ".json")), readFile(testing::builtinSceneFile(name))) << name;
  }
  std::filesystem::remove_all(dir);
}

// The table docs/api.md holds (settings_doc_test.cpp compares the two) comes from the program.
TEST(SceneCli, SettingsPrintsTheFieldTable) {
  const Result result = runCli("settings --markdown");
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out, demos::settingsMarkdown());
  const Result text = runCli("settings");
  EXPECT_NE(text.out.find("contact_hertz"), std::string::npos) << text.out;
}

// Each world setting has a flag, named after its key, and --help lists it.
TEST(SceneCli, EveryWorldSettingHasAFlag) {
  const Result help = runCli("run --help");
  EXPECT_EQ(help.status, 0) << help.err;
  for (const char* flag :
       {"--contact-hertz X", "--splitting-axes A,B,C", "--gravity X,Y,Z", "--sleeping BOOL"}) {
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag << "\n" << help.out;
  }
  const Result run =
      runCli("run tower --steps 3 --solver sequential_impulse --baumgarte 0.3 --gravity 0,-1.62,0");
  EXPECT_EQ(run.status, 0) << run.err;
  const Result bad = runCli("run tower --baumgarte 2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--baumgarte = 2: must lie in [0, 1]"), std::string::npos) << bad.err;
}

TEST(SceneCli, WithoutAScenePrintsUsage) {
  for (const char* arguments : {"", "run"}) {
    const Result result = runCli(arguments);
    EXPECT_EQ(result.status, 2) << arguments;
    EXPECT_NE(result.err.find("usage: tumble run SCENE"), std::string::npos) << arguments;
  }
}

TEST(SceneCli, BadArgumentsExitWithStatus2) {
  const std::filesystem::path bad = tempFile("bad_scene.json");
  std::ofstream(bad)
      << R"({"format": "tumble-scene/1", "bodies": [{"shape": {"box": {"size": [1, 0, 1]}}}]})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run no_such_scene", "no built-in scene"},
      {"run tower --steps -1", "--steps = -1"},
      {"run tower --steps 1e3", "--steps = 1e3: not a whole number"},
      {"run tower --seconds nan", "--seconds = nan: not a number"},
      {"run tower --steps 3 --seconds 1", "give at most one"},
      {"run tower --every 0", "--every = 0"},
      {"run tower --dt 0", "--dt = 0"},
      {"run tower --dt 2", "--dt = 2"},
      {"run tower --integrator rk4", "--integrator = rk4: unknown"},
      {"run tower --solver pgs", "--solver = pgs: unknown"},
      {"run tower --substeps 0", "--substeps = 0"},
      {"run tower --threads 257", "--threads = 257"},
      {"run tower --threads -1", "--threads = -1"},
      {"run tower --iterations 99999999999999999999", "--iterations"},
      {"run tower --frobnicate 1", "--frobnicate: unknown option"},
      {"run tower --fast", "--fast: unknown option; tumble run takes --steps N, --seconds T"},
      {"run tower --fast --steps 3", "--fast: unknown option"},
      {"run tower --csv --steps 3", "--csv: needs a value (got the option --steps instead)"},
      {"run tower --steps 3 --steps 4", "--steps: given twice (3, then 4); give it once"},
      {"run tower --csv /nonexistent/a.csv --csv /nonexistent/b.csv",
       "--csv: given twice (/nonexistent/a.csv, then /nonexistent/b.csv)"},
      {"run tower --dt 1e-300", "--dt = 1e-300: over the scene's duration of 10 s that is 1e+301 "
                                "steps, more than the limit of 1000000000"},
      {"run tower --seconds 1e12", "--seconds = 1e+12: at the scene's dt of 0.0166667 s"},
      {"run tower --seconds 1e300 --dt 1e-300", "--seconds = 1e+300, --dt = 1e-300: together "
                                                "that is more than 1e308 steps"},
      {"run tower --steps", "--steps: needs a value"},
      {"run tower bounce", "give only one scene"},
      {"run tower --csv /nonexistent/dir/out.csv",
       "--csv = /nonexistent/dir/out.csv: the folder /nonexistent/dir does not exist"},
      {"run '" + bad.string() + "'", bad.string() + ": bodies[0].shape.box.size[1]"},
      {"run /nonexistent.json", "no such file"},
      {"frobnicate", "unknown command"},
      {"list everything", "list: takes no arguments"},
      {"export-scenes", "export-scenes: takes one folder"},
  };
  for (const auto& [arguments, fragment] : cases) {
    const Result result = runCli(arguments);
    EXPECT_EQ(result.status, 2) << arguments << "\n" << result.err;
    EXPECT_NE(result.err.find(fragment), std::string::npos)
        << arguments << ": stderr \"" << result.err << "\" lacks \"" << fragment << "\"";
    EXPECT_EQ(result.out, "") << arguments;
  }
  std::filesystem::remove(bad);
}

TEST(SceneCli, StepLimitNamesOnlyTheOptionsGiven) {
  const Result result = runCli("run tower --dt 1e-300");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.err.find("--seconds"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("--dt = 1e-300"), std::string::npos) << result.err;

  // Neither given: the scene file is what asks for too many steps, and the message says so.
  const std::filesystem::path scene = tempFile("long.json");
  std::ofstream(scene) << R"({"format": "tumble-scene/1", "world": {"dt": 0.001, "duration": 1e9},
      "bodies": [{"shape": {"sphere": {"radius": 1}}}]})";
  const Result fromFile = runCli("run '" + scene.string() + "'");
  EXPECT_EQ(fromFile.status, 2);
  EXPECT_NE(fromFile.err.find(
                "scene duration = 1e+09 s, dt = 0.001 s: together that is 1e+12 steps"),
            std::string::npos)
      << fromFile.err;
  EXPECT_EQ(fromFile.err.find("--seconds"), std::string::npos) << fromFile.err;
  EXPECT_EQ(fromFile.err.find("--dt ="), std::string::npos) << fromFile.err;
  std::filesystem::remove(scene);
}

// A folder of its own for each test, with a copy of the bounce scene in it.
class SceneCliFiles : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = tempFile(std::string(test->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    scene_ = dir_ / "bounce.json";
    std::filesystem::copy_file(testing::builtinSceneFile("bounce"), scene_);
    sceneText_ = readFile(scene_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string quoted(const std::filesystem::path& path) const { return "'" + path.string() + "'"; }

  std::filesystem::path dir_, scene_;
  std::string sceneText_;
};

TEST_F(SceneCliFiles, RefusesAnOutputThatIsTheSceneFile) {
  std::filesystem::create_symlink(scene_, dir_ / "link.json");
  std::filesystem::create_hard_link(scene_, dir_ / "hard.json");
  std::filesystem::create_directories(dir_ / "sub");
  const std::vector<std::string> aliases = {scene_.string(), (dir_ / "." / "bounce.json").string(),
                                            (dir_ / "sub" / ".." / "bounce.json").string(),
                                            (dir_ / "link.json").string(),
                                            (dir_ / "hard.json").string()};
  for (const std::string& alias : aliases) {
    for (const char* flag : {"--csv", "--png"}) {
      const Result result =
          runCli("run " + quoted(scene_) + " --steps 2 " + flag + " '" + alias + "'");
      EXPECT_EQ(result.status, 2) << flag << " " << alias << "\n" << result.err;
      EXPECT_NE(result.err.find(std::string(flag) + " = " + alias + ": is the scene file"),
                std::string::npos)
          << result.err;
      EXPECT_EQ(result.out, "");
      ASSERT_EQ(readFile(scene_), sceneText_) << flag << " " << alias << " overwrote the scene";
    }
  }
  // Relative to the working directory, and given as a built-in scene's name.
  const Result relative =
      runCli("run bounce.json --csv ./bounce.json", "cd " + quoted(dir_) + " &&");
  EXPECT_EQ(relative.status, 2) << relative.err;
  EXPECT_NE(relative.err.find("--csv = ./bounce.json: is the scene file"), std::string::npos)
      << relative.err;
  const Result builtin =
      runCli("run bounce --csv " + quoted(dir_ / "link.json"), "TUMBLE_SCENES_DIR=" + quoted(dir_));
  EXPECT_EQ(builtin.status, 2) << builtin.err;
  EXPECT_NE(builtin.err.find("is the scene file"), std::string::npos) << builtin.err;
  EXPECT_EQ(readFile(scene_), sceneText_);
}

TEST_F(SceneCliFiles, RefusesTwoOutputsAtOnePath) {
  const std::filesystem::path out = dir_ / "out.dat";
  for (const std::string& png : {out.string(), (dir_ / "." / "out.dat").string()}) {
    const Result result = runCli("run " + quoted(scene_) + " --steps 2 --csv " + quoted(out) +
                                 " --png '" + png + "'");
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_NE(result.err.find("--png = " + png + ": the same file as --csv = " + out.string()),
              std::string::npos)
        << result.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "nothing is written before the checks pass";
  }
}

TEST_F(SceneCliFiles, ChecksEveryOutputBeforeTheRun) {
  const std::filesystem::path csv = dir_ / "trace.csv";
  const std::filesystem::path plain = dir_ / "plain.txt";
  std::ofstream(plain) << "keep me";
  std::filesystem::create_symlink(dir_ / "missing" / "x.csv", dir_ / "dangling.csv");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--png " + quoted(dir_ / "no" / "x.png"),
       "the folder " + (dir_ / "no").string() + " does not exist"},
      {"--png " + quoted(dir_), "is a folder"},
      {"--png " + quoted(plain / "x.png"), plain.string() + " is not a folder"},
      {"--png /dev/null", "--png = /dev/null: not a regular file"},
      {"--png ''", "--png = : an empty path"},
      {"--png " + quoted(dir_ / "dangling.csv"), "a symbolic link to a file that does not exist"},
  };
  for (const auto& [png, fragment] : cases) {
    // The CSV is fine and would be written first: it must not even be created.
    const Result result =
        runCli("run " + quoted(scene_) + " --steps 2 --csv " + quoted(csv) + " " + png);
    EXPECT_EQ(result.status, 2) << png << "\n" << result.err;
    EXPECT_NE(result.err.find(fragment), std::string::npos)
        << png << ": stderr \"" << result.err << "\" lacks \"" << fragment << "\"";
    EXPECT_EQ(result.out, "") << png;
    EXPECT_FALSE(std::filesystem::exists(csv)) << png;
  }
  const Result folder = runCli("run " + quoted(scene_) + " --csv " + quoted(dir_));
  EXPECT_EQ(folder.status, 2);
  EXPECT_NE(folder.err.find("--csv = " + dir_.string() + ": is a folder"), std::string::npos)
      << folder.err;
  EXPECT_EQ(readFile(plain), "keep me");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "missing"));
}

// /dev/full opens and then fails every write; like any device it is refused before the run.
TEST_F(SceneCliFiles, RefusesADeviceAsTheCsvFile) {
  ASSERT_TRUE(std::filesystem::is_character_file("/dev/full"));
  const Result result = runCli("run " + quoted(scene_) + " --steps 5 --csv /dev/full");
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("--csv = /dev/full: not a regular file"), std::string::npos)
      << result.err;
  EXPECT_EQ(result.out, "");
}

// A file size limit makes the kernel refuse writes part-way (with SIGXFSZ ignored, as EFBIG):
// the run stops at the step whose rows did not fit and says so.
TEST_F(SceneCliFiles, StopsAtTheStepWhoseRowsCouldNotBeWritten) {
  const std::filesystem::path csv = dir_ / "trace.csv";
  constexpr int kSteps = 5000;
  const Result result =
      runCli("run tower --steps " + std::to_string(kSteps) + " --csv " + quoted(csv),
             "trap '' XFSZ; ulimit -f 40; exec");
  ASSERT_EQ(result.status, 1) << result.err;
  EXPECT_EQ(result.out, "") << "the run stopped, so there is no summary";
  const std::string lead = "tumble: --csv = " + csv.string() + ": writing the rows of step ";
  ASSERT_EQ(result.err.rfind(lead, 0), 0u) << result.err;
  const int failed = std::stoi(result.err.substr(lead.size()));
  EXPECT_GT(failed, 0);
  EXPECT_LT(failed, kSteps);
  EXPECT_NE(result.err.find(" failed: File too large\n"), std::string::npos) << result.err;

  // Every step before it is in the file whole; of the failed one at most a part; nothing after.
  const std::string text = readFile(csv);
  const std::vector<std::string> lines = splitLines(text.substr(0, text.rfind('\n') + 1));
  const std::size_t bodies = buildWorld(testing::loadBuiltinScene("tower"))->bodyCount();
  std::map<int, std::size_t> rowsPerStep;
  for (std::size_t i = 1; i < lines.size(); ++i) ++rowsPerStep[std::stoi(splitFields(lines[i])[0])];
  for (int step = 0; step < failed; ++step) EXPECT_EQ(rowsPerStep[step], bodies) << "step " << step;
  EXPECT_LT(rowsPerStep[failed], bodies);
  EXPECT_EQ(rowsPerStep.rbegin()->first <= failed, true);
}

TEST(SceneCli, SummaryHasNoNanAndSaysWhenARelativeChangeIsUndefined) {
  // The ball starts at rest: its energy starts at 0 and ends above it.
  const Result result = runCli("run bounce --steps 30");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("0.000000000000 J -> "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("relative change undefined: it starts at 0"), std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("(change +"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("|L - L0| / |L0| undefined: it starts at 0"), std::string::npos)
      << result.out;
  EXPECT_EQ(result.out.find("nan"), std::string::npos) << result.out;

  // Where the start is not 0 both changes are given.
  const Result spinning = runCli("run dzhanibekov --steps 30");
  ASSERT_EQ(spinning.status, 0) << spinning.err;
  EXPECT_NE(spinning.out.find("relative change "), std::string::npos) << spinning.out;
  EXPECT_EQ(spinning.out.find("undefined"), std::string::npos) << spinning.out;
}

TEST_F(SceneCliFiles, ARunThatOutranTheSpeculativeMarginSaysSo) {
  std::ofstream(scene_) << R"({"format": "tumble-scene/1", "name": "shot",
      "world": {"gravity": [0, 0, 0]},
      "bodies": [{"name": "bullet", "shape": {"sphere": {"radius": 0.05}},
                  "linear_velocity": [500, 0, 0]}]})";
  const Result result = runCli("run " + quoted(scene_) + " --steps 3");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.err.find("warning: 3 steps (the first: step 1)"), std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("'bullet' at 500 m/s"), std::string::npos) << result.err;

  const Result quiet = runCli("run tower --steps 3");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("warning"), std::string::npos) << quiet.err;
}

TEST_F(SceneCliFiles, SummaryOfAnEnergyBeyondADoubleHasNoNan) {
  // Finite velocities whose energy 1/2 m v^2 overflows a double.
  std::ofstream(scene_) << R"({"format": "tumble-scene/1", "name": "huge",
      "world": {"gravity": [0, 0, 0]},
      "bodies": [{"name": "a", "shape": {"sphere": {"radius": 1}}, "mass": 1e15,
                  "linear_velocity": [0, 0, 0], "angular_velocity": [1e300, 0, 0]}]})";
  const Result result = runCli("run " + quoted(scene_) + " --steps 0");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.out.find("nan"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("overflows a double"), std::string::npos) << result.out;
}

TEST_F(SceneCliFiles, PrintsNamesAndPathsWithTheirControlCharactersSpelledOut) {
  const auto holdsRawControl = [](const std::string& text) {
    return std::any_of(text.begin(), text.end(), [](char c) {
      return (static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f;
    });
  };
  // A scene file whose path holds an escape sequence, and a bad value to report.
  const std::filesystem::path evil = dir_ / "evil\x1b]0;owned\x07.json";
  std::ofstream(evil)
      << R"({"format": "tumble-scene/1", "bodies": [{"shape": {"sphere": {"radius": -1}}}]})";
  const Result result = runCli("run " + quoted(evil));
  EXPECT_EQ(result.status, 2);
  EXPECT_FALSE(holdsRawControl(result.err)) << result.err;
  EXPECT_NE(result.err.find("evil\\x1b]0;owned\\x07.json"), std::string::npos) << result.err;

  // Names from inside a file: printed spelled out, or refused by the reader with a message that
  // is spelled out too.
  std::ofstream(scene_)
      << "{\"format\": \"tumble-scene/1\", \"name\": \"s\\u001b[2J\", "
         "\"description\": \"d\\u001b[31m\", \"world\": {\"gravity\": [0, 0, 0]}, "
         "\"bodies\": [{\"name\": \"b\\u001b]0;x\\u0007\", "
         "\"shape\": {\"sphere\": {\"radius\": 1}}}]}";
  const Result named = runCli("run " + quoted(scene_) + " --steps 1");
  EXPECT_FALSE(holdsRawControl(named.out)) << named.out;
  EXPECT_FALSE(holdsRawControl(named.err)) << named.err;
  if (named.status == 0) {
    EXPECT_NE(named.out.find("scene s\\x1b[2J: d\\x1b[31m"), std::string::npos) << named.out;
    EXPECT_NE(named.out.find("b\\x1b]0;x\\x07"), std::string::npos) << named.out;
  } else {
    EXPECT_EQ(named.status, 2) << named.err;
  }

  const Result command = runCli("'frob\x1b[2J'");
  EXPECT_EQ(command.status, 2);
  EXPECT_NE(command.err.find("frob\\x1b[2J: unknown command"), std::string::npos) << command.err;
}

TEST_F(SceneCliFiles, ReportsTheEnginesErrorWithTheStepItRefused) {
  // Coasting out at 1 km/s, 100 m short of the 1e7 m coordinate limit.
  std::ofstream(scene_) << R"({"format": "tumble-scene/1", "name": "comet",
      "world": {"gravity": [0, 0, 0], "dt": 0.01},
      "bodies": [{"name": "comet", "shape": {"sphere": {"radius": 1}}, "mass": 1,
                  "position": [9999900, 0, 0], "linear_velocity": [1000, 0, 0]}]})";
  // What the engine itself says, and at which step, for the same scene.
  const std::unique_ptr<World> world = buildWorld(loadScene(scene_));
  std::string engineMessage;
  std::uint64_t refused = 0;
  while (engineMessage.empty() && world->stepCount() < 1000) {
    try {
      world->step(0.01);
    } catch (const Error& e) {
      engineMessage = e.what();
      refused = world->stepCount() + 1;
    }
  }
  ASSERT_FALSE(engineMessage.empty()) << "the engine let the body past 1e7 m";

  const Result result = runCli("run " + quoted(scene_) + " --steps 1000");
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(result.err,
            "tumble: comet: step " + std::to_string(refused) + ": " + engineMessage + "\n");
  EXPECT_EQ(result.out, "");
}

}  // namespace
}  // namespace tumble
