#pragma once
// A GLFW window with an OpenGL 3.3 core context, visible for the viewer or hidden for offscreen
// rendering. Throws tumble::Error when there is no display or no such context.

#include <string>

struct GLFWwindow;

namespace tumble::viewer {

/// Whether a display server is named in the environment: X11 (DISPLAY) or Wayland.
bool displayAvailable();

/// What to tell someone who has no display.
std::string noDisplayMessage();

class GlWindow {
public:
  struct Options {
    int width = 1280;  ///< pixels
    int height = 720;  ///< pixels
    std::string title = "Tumble";
    bool visible = true;
    bool vsync = true;
  };

  explicit GlWindow(const Options& options);
  ~GlWindow();
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  void swapBuffers();
  /// Pixels of the drawable area (differs from the window size on high-density screens).
  void framebufferSize(int& width, int& height) const;
  /// Framebuffer pixels per window (cursor) unit, horizontally and vertically.
  void contentScale(double& x, double& y) const;

private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace tumble::viewer
