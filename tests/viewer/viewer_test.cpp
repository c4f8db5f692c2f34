// tumble-viewer run for real, on a private Xvfb server with Mesa's software OpenGL: it renders
// the scene, its screenshot shows each body where the camera projects it, and a scripted click
// off a cube's centre spins the cube about r x F.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "png_image.h"
#include "tumble/scene.h"
#include "viewer_process.h"
#include "xvfb_display.h"

namespace tumble::testing {
namespace {

namespace fs = std::filesystem;

const std::string kViewer = TUMBLE_VIEWER;
const std::string kCli = TUMBLE_CLI;

// The renderer's clear colour (0.16, 0.18, 0.22) as bytes.
constexpr std::array<int, 3> kBackground = {41, 46, 56};

class Viewer : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    try {
      display_ = std::make_unique<XvfbDisplay>();
    } catch (const std::exception& e) {
      displayError_ = e.what();
    }
  }
  static void TearDownTestSuite() { display_.reset(); }

  void SetUp() override {
    if (!display_) GTEST_FAIL() << displayError_;
    dir_ = fs::temp_directory_path() / ("tumble-viewer-test-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path file(const std::string& name) const { return dir_ / name; }

  static ProcessResult viewer(const std::string& arguments) {
    return runCommand(kViewer + " " + arguments);
  }

  static std::unique_ptr<XvfbDisplay> display_;
  static std::string displayError_;
  fs::path dir_;
};

std::unique_ptr<XvfbDisplay> Viewer::display_;
std::string Viewer::displayError_;

const ReportLine& bodyNamed(const std::vector<ReportLine>& bodies, const std::string& name) {
  for (const ReportLine& body : bodies) {
    if (body.get("name") == name) return body;
  }
  throw std::runtime_error("no body line for " + name);
}

double chromaDistance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

TEST_F(Viewer, RendersTheSceneNotABlankFrame) {
  const fs::path png = file("frame.png");
  const ProcessResult run =
      viewer("tutorial --frames 2 --width 800 --height 450 --screenshot " + png.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const RgbImage image = readPng(png);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 450);

  std::size_t background = 0, floor = 0, saturated = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto c = image.at(x, y);
      const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
      if (c == kBackground) ++background;
      else if (hi - lo < 12 && hi > 70) ++floor;  // grey and lit: the floor
      else if (hi - lo > 60) ++saturated;         // a palette colour: a body
    }
  }
  const double pixels = double(image.width) * image.height;
  // Lambert shading, the grid and antialiasing give thousands of shades; a blank or
  // clear-only frame has one or two.
  EXPECT_GT(distinctColours(image), 1000u);
  EXPECT_GT(background / pixels, 0.05) << "no sky above the floor";
  EXPECT_LT(background / pixels, 0.6) << "mostly the clear colour";
  EXPECT_GT(floor / pixels, 0.2) << "no floor";
  EXPECT_GT(saturated, 2000u) << "no bodies";
}

TEST_F(Viewer, ScreenshotShowsEachBodyWhereTheCameraProjectsIt) {
  const fs::path png = file("bodies.png");
  const ProcessResult run = viewer("tutorial --frames 2 --no-panel --screenshot " + png.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const RgbImage image = readPng(png);
  const std::vector<ReportLine> bodies = reportLines(run, "body");
  ASSERT_EQ(bodies.size(), 8u) << run.output;  // the floor and seven bodies

  int checked = 0;
  for (const ReportLine& body : bodies) {
    if (body.get("name") == "floor" || body.get("pixel") == "none") continue;
    const std::vector<double> p = body.numbers("pixel");
    const std::vector<double> c = body.numbers("colour");
    const auto expected = chromaticity({int(c[0]), int(c[1]), int(c[2])});
    // A body's centre of mass is inside it, so the front surface covers its projection: a
    // pixel there (within 2 px, for rounding) has the body's hue. The floor and the sky are
    // grey-blue, at least 0.1 away in chromaticity from every palette colour.
    double nearest = 1.0;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = int(std::lround(p[0])) + dx, y = int(std::lround(p[1])) + dy;
        ASSERT_TRUE(x >= 0 && y >= 0 && x < image.width && y < image.height) << body.get("name");
        nearest = std::min(nearest, chromaDistance(chromaticity(image.at(x, y)), expected));
      }
    }
    EXPECT_LT(nearest, 0.03) << body.get("name") << " is not drawn at " << body.get("pixel");
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

TEST_F(Viewer, ClickOffACubesCentreSpinsItAboutRCrossF) {
  // Where the cubes are on screen just before frame 3 (the end of frame 2).
  const ProcessResult look = viewer("tutorial --frames 2 --no-panel");
  ASSERT_EQ(look.status, 0) << look.output;
  const std::vector<ReportLine> bodies = reportLines(look, "body");
  const std::vector<double> cube = bodyNamed(bodies, "cube-1.5m").numbers("pixel");
  const std::vector<double> neighbour = bodyNamed(bodies, "cube-1m").numbers("pixel");
  // The cubes' centres are 2 m apart in x, which gives the scale at their depth. Aim 0.45 m right
  // of and 0.4 m above the 1.5 m cube's centre: on its front face, well off-centre.
  const double pixelsPerMetre = std::hypot(cube[0] - neighbour[0], cube[1] - neighbour[1]) / 2.0;
  const double x = cube[0] + 0.45 * pixelsPerMetre, y = cube[1] - 0.4 * pixelsPerMetre;

  const ProcessResult run = viewer("tutorial --frames 3 --no-panel --click " + std::to_string(x) +
                                   "," + std::to_string(y) + "@3");
  ASSERT_EQ(run.status, 0) << run.output;
  const std::vector<ReportLine> clicks = reportLines(run, "click");
  ASSERT_EQ(clicks.size(), 1u) << run.output;
  const ReportLine& click = clicks[0];
  ASSERT_EQ(click.get("body"), "cube-1.5m") << run.output;

  const Vec3 r = click.vec("point") - click.vec("centre");
  const Vec3 d = click.vec("direction");
  const Vec3 force = click.vec("force");
  const Vec3 deltaOmega = click.vec("omega_after") - click.vec("omega_before");
  EXPECT_NEAR(d.norm(), 1.0, 1e-9);
  EXPECT_NEAR((force.normalized() - d).norm(), 0.0, 1e-9) << "the push is along the ray";
  EXPECT_GT(r.cross(d).norm(), 0.3) << "the hit is not off-centre enough to test the lever arm";

  // The cube's inertia is isotropic, I = 2/3 m a^2 for half extent a, so the angular impulse
  // (r x F) dt turns into dw = (r x F) dt / I along r x F exactly. The tutorial scene's cube is in
  // the air at frame 3 (its base is 1.25 m up), so no contact acts; gravity has no torque about
  // the centre; the only other change in the step is the chapter's per-frame damping,
  // w <- w (1 - 0.2 dt), 0.3 % of w. The cosine is then 1 - 1e-5, so 0.99 leaves room for
  // round-off while a wrong sign (-1), a swapped cross product (-1) or torque about the wrong
  // point (the ray through the centre gives none) fails.
  const Scene scene = loadScene(fs::path(TUMBLE_SCENES_DIR) / "tutorial.json");
  const auto def = std::find_if(scene.bodies.begin(), scene.bodies.end(),
                                [](const BodyDef& b) { return b.name == "cube-1.5m"; });
  ASSERT_NE(def, scene.bodies.end());
  const double a = std::get<collision::Box>(def->shape).halfExtents.x();
  const double inertia = 2.0 / 3.0 * def->mass.value() * a * a;
  const Vec3 expected = r.cross(force) * scene.dt / inertia;

  const double cosine = deltaOmega.dot(expected) / (deltaOmega.norm() * expected.norm());
  EXPECT_GT(cosine, 0.99) << "dw " << deltaOmega.transpose() << ", (r x F) dt / I "
                          << expected.transpose();
  // The magnitude too: within 2 %, above the 0.3 % of damping.
  EXPECT_NEAR(deltaOmega.norm() / expected.norm(), 1.0, 0.02);
}

TEST_F(Viewer, HeadlessRunWritesAPngOfTheLastFrame) {
  const fs::path png = file("run.png");
  const ProcessResult run = runCommand(kCli + " run tutorial --steps 30 --png " + png.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const RgbImage image = readPng(png);
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 720);
  EXPECT_GT(distinctColours(image), 1000u);
}

TEST_F(Viewer, BadOptionsAreNamedBeforeAnyWindowOpens) {
  const std::string noDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY ";
  const ProcessResult unknown = runCommand(noDisplay + kViewer + " tutorial --fast");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("--fast: unknown option"), std::string::npos) << unknown.output;
  const ProcessResult missing = runCommand(noDisplay + kViewer + " tutorial --width");
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("--width: needs a value"), std::string::npos) << missing.output;
  const ProcessResult twice = runCommand(noDisplay + kViewer + " tutorial --width 640 --width 800");
  EXPECT_EQ(twice.status, 2) << twice.output;
  EXPECT_NE(twice.output.find("--width: given twice (640, then 800)"), std::string::npos)
      << twice.output;
  // Clicks are a list: two of them are no repeat, so only the missing display stops this run.
  const ProcessResult clicks =
      runCommand(noDisplay + kViewer + " tutorial --frames 2 --click 1,1@1 --click 2,2@2");
  EXPECT_NE(clicks.output.find("no display"), std::string::npos) << clicks.output;
}

TEST_F(Viewer, WithoutADisplayBothSayWhyAndFail) {
  const std::string noDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY ";
  const ProcessResult viewerRun = runCommand(noDisplay + kViewer + " tutorial --frames 1");
  EXPECT_EQ(viewerRun.status, 2) << viewerRun.output;
  EXPECT_NE(viewerRun.output.find("no display"), std::string::npos) << viewerRun.output;

  const fs::path png = file("none.png");
  const ProcessResult cliRun =
      runCommand(noDisplay + kCli + " run tutorial --steps 1 --png " + png.string());
  EXPECT_EQ(cliRun.status, 2) << cliRun.output;
  EXPECT_NE(cliRun.output.find("--png: no display"), std::string::npos) << cliRun.output;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace tumble::testing
