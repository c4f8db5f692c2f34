#include "viewer_app.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "../scene_files.h"
#include "debug_lines.h"
#include "frame_capture.h"
#include "gl.h"
#include "gl_window.h"
#include "orbit_camera.h"
#include "panel.h"
#include "picking.h"
#include "png_writer.h"
#include "renderer.h"
#include "scene_catalog.h"
#include "script_report.h"
#include "tumble/scene.h"

namespace tumble::viewer {
namespace {

// At most this many steps per drawn frame, so a slow frame cannot snowball into slower ones.
constexpr int kMaxStepsPerFrame = 4;

// Pixels the panel takes from the right edge (panel.cpp's width and margin).
constexpr double kPanelWidth = 316.0;

enum class Drag { None, Orbit, Pan };

}  // namespace

struct ViewerApp::State {
  ViewerOptions options;
  GlWindow window;
  Renderer renderer;
  OrbitCamera camera;
  PanelState panel;
  Scene scene;
  std::unique_ptr<World> world;
  DebugLines lines;
  SpringGrab grab;

  Drag drag = Drag::None;
  bool leftWasDown = false, rightWasDown = false, middleWasDown = false;
  double lastX = 0.0, lastY = 0.0;  // framebuffer pixels
  double scroll = 0.0;              // wheel steps since the last frame
  double lag = 0.0;                 // s of simulated time owed to real time
  double lastTime = 0.0;

  explicit State(const ViewerOptions& o)
      : options(o),
        window(GlWindow::Options{o.width, o.height, "Tumble viewer", true, !o.frames}) {}

  void open(const std::filesystem::path& file) {
    Scene loaded = loadScene(file);
    std::unique_ptr<World> built = buildWorld(loaded);
    scene = std::move(loaded);
    world = std::move(built);
    panel.sceneLabel = file.stem().string();
    panel.dt = scene.dt;
    panel.settings = scene.settings;
    panel.message.clear();
    grab.end();
    frameScene();
  }

  void reset() {
    Scene edited = scene;
    edited.settings = panel.settings;
    world = buildWorld(edited);
    grab.end();
    panel.message.clear();
    frameScene();
  }

  // With the panel up, the scene is framed in the part of the window left of it. The energy
  // plot starts again with the scene.
  void frameScene() {
    int w = 0, h = 0;
    window.framebufferSize(w, h);
    const double free = options.panel ? std::max(w - kPanelWidth, w / 2.0) : double(w);
    camera.frame(*world, free / std::max(h, 1));
    camera.pan(-(w - free) / 2.0, 0.0, h);
    panel.energy.clear();
    panel.energy.record(*world);
  }

  // Cursor position in framebuffer pixels, the unit the camera and the screenshot use.
  void cursor(double& x, double& y) const {
    double sx = 1.0, sy = 1.0;
    window.contentScale(sx, sy);
    glfwGetCursorPos(window.handle(), &x, &y);
    x *= sx;
    y *= sy;
  }

  Ray rayAt(double x, double y) const {
    int w = 0, h = 0;
    window.framebufferSize(w, h);
    return camera.rayThroughPixel(x, y, w, h);
  }

  void handleMouse() {
    GLFWwindow* win = window.handle();
    const bool left = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool right = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    const bool middle = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    const bool shift = glfwGetKey(win, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(win, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    double x = 0.0, y = 0.0;
    cursor(x, y);
    const bool overPanel = options.panel && ImGui::GetIO().WantCaptureMouse;
    int w = 0, h = 0;
    window.framebufferSize(w, h);

    if (left && !leftWasDown && !overPanel) {
      if (shift) {
        drag = Drag::Pan;
      } else if (!pushBody(*world, rayAt(x, y), panel.clickForce)) {
        drag = Drag::Orbit;  // the click missed every dynamic body
      }
    }
    if (middle && !middleWasDown && !overPanel) drag = Drag::Pan;
    if (!left && !middle) drag = Drag::None;
    if (drag == Drag::Orbit) camera.orbit(x - lastX, y - lastY);
    if (drag == Drag::Pan) camera.pan(x - lastX, y - lastY, h);

    if (right && !rightWasDown && !overPanel) grab.begin(*world, rayAt(x, y), camera.forward());
    if (!right) grab.end();
    if (grab.active()) grab.aim(rayAt(x, y));

    if (scroll != 0.0 && !overPanel) camera.zoom(scroll);
    scroll = 0.0;
    leftWasDown = left;
    rightWasDown = right;
    middleWasDown = middle;
    lastX = x;
    lastY = y;
  }

  // Returns false, with the message in the panel, if the world refused the step.
  bool step() {
    try {
      grab.apply(*world);
      world->step(panel.dt);
      panel.energy.record(*world);
      return true;
    } catch (const Error& e) {
      panel.message = e.what();
      panel.paused = true;
      return false;
    }
  }

  void handlePanelRequests() {
    if (panel.loadRequested) {
      panel.loadRequested = false;
      try {
        open(demos::resolveScene(panel.sceneNames[panel.sceneIndex]));
      } catch (const Error& e) {
        panel.message = e.what();
      }
    }
    if (panel.settingsChanged) {
      panel.settingsChanged = false;
      try {
        world->setSettings(panel.settings);
      } catch (const Error& e) {
        panel.message = e.what();
        panel.settings = world->settings();
      }
    }
    if (panel.resetRequested) {
      panel.resetRequested = false;
      reset();
    }
  }

  void beginUi() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (options.panel) drawPanel(panel, *world);
    ImGui::Render();
  }

  void drawScene(int width, int height) {
    lines.clear();
    collectDebugLines(*world, panel.toggles, lines);
    grab.draw(*world, lines);
    renderer.draw(*world, camera, lines, width, height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
};

namespace {

void onScroll(GLFWwindow* window, double, double dy) {
  if (auto* scroll = static_cast<double*>(glfwGetWindowUserPointer(window))) *scroll += dy;
}

}  // namespace

ViewerApp::ViewerApp(const ViewerOptions& options) : state_(std::make_unique<State>(options)) {
  State& s = *state_;
  for (const catalog::SceneEntry& entry : catalog::scenes())
    s.panel.sceneNames.push_back(entry.name);
  const std::filesystem::path file = demos::resolveScene(options.scene);
  const auto found = std::find(s.panel.sceneNames.begin(), s.panel.sceneNames.end(), options.scene);
  s.panel.sceneIndex =
      found == s.panel.sceneNames.end() ? -1 : int(found - s.panel.sceneNames.begin());
  s.panel.toggles = options.draw;
  s.open(file);

  // Our scroll callback goes in first: ImGui's backend chains to it.
  glfwSetWindowUserPointer(s.window.handle(), &s.scroll);
  glfwSetScrollCallback(s.window.handle(), onScroll);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(s.window.handle(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

ViewerApp::~ViewerApp() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

int ViewerApp::run() {
  State& s = *state_;
  if (!s.options.frames) {
    s.lastTime = glfwGetTime();
    while (!s.window.shouldClose()) {
      glfwPollEvents();
      s.beginUi();
      s.handlePanelRequests();
      s.handleMouse();
      const double now = glfwGetTime();
      s.lag = std::min(s.lag + (now - s.lastTime), kMaxStepsPerFrame * s.panel.dt);
      s.lastTime = now;
      if (s.panel.paused) {
        s.lag = 0.0;
        if (s.panel.stepRequested) s.step();
      } else {
        while (s.lag >= s.panel.dt && s.step()) s.lag -= s.panel.dt;
      }
      s.panel.stepRequested = false;
      int w = 0, h = 0;
      s.window.framebufferSize(w, h);
      s.drawScene(w, h);
      s.window.swapBuffers();
    }
    return 0;
  }

  // Scripted: frame f applies the clicks for f, takes one step, prints, draws.
  const int frames = *s.options.frames;
  std::optional<FrameCapture> capture;
  for (int frame = 1; frame <= frames; ++frame) {
    glfwPollEvents();
    s.beginUi();
    std::vector<std::pair<ScriptedClick, std::optional<Push>>> pushes;
    for (const ScriptedClick& click : s.options.clicks) {
      if (click.frame == frame)
        pushes.emplace_back(click,
                            pushBody(*s.world, s.rayAt(click.x, click.y), s.panel.clickForce));
    }
    if (!s.step()) {
      std::fprintf(stderr, "tumble-viewer: frame %d: %s\n", frame, s.panel.message.c_str());
      return 1;
    }
    for (const auto& [click, push] : pushes) reportClick(*s.world, click, push);
    int w = 0, h = 0;
    s.window.framebufferSize(w, h);
    if (frame == frames && s.options.screenshot) {
      capture.emplace(w, h);
      capture->bind();
      s.drawScene(w, h);
      writePng(capture->read(), *s.options.screenshot);
      reportScreenshot(*s.options.screenshot, w, h);
    }
    s.drawScene(w, h);
    s.window.swapBuffers();
    if (frame == frames) reportBodies(*s.world, s.camera, w, h);
  }
  return 0;
}

}  // namespace tumble::viewer
