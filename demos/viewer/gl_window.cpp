#include "gl_window.h"

#include <cstdlib>

#include "gl.h"
#include "tumble/error.h"

namespace tumble::viewer {
namespace {

// GLFW reports errors through a callback; the last one goes into the exception we throw.
std::string lastGlfwError;

void recordGlfwError(int code, const char* description) {
  lastGlfwError = std::string(description) + " (GLFW error " + std::to_string(code) + ")";
}

// GLFW is initialised once per process and terminated when the last window goes.
int openWindows = 0;

}  // namespace

bool displayAvailable() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

std::string noDisplayMessage() {
  return "no display: DISPLAY and WAYLAND_DISPLAY are unset (run it on a desktop, or under "
         "xvfb-run -a for software rendering)";
}

GlWindow::GlWindow(const Options& options) {
  if (!displayAvailable()) throw Error(noDisplayMessage());
  glfwSetErrorCallback(recordGlfwError);
  if (openWindows == 0 && !glfwInit()) throw Error("cannot start GLFW: " + lastGlfwError);
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  window_ =
      glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!window_) {
    if (openWindows == 0) glfwTerminate();
    throw Error("cannot open a " + std::to_string(options.width) + "x" +
                std::to_string(options.height) + " window with OpenGL 3.3 core: " + lastGlfwError);
  }
  ++openWindows;
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options.vsync ? 1 : 0);
}

GlWindow::~GlWindow() {
  glfwDestroyWindow(window_);
  if (--openWindows == 0) glfwTerminate();
}

bool GlWindow::shouldClose() const { return glfwWindowShouldClose(window_); }

void GlWindow::swapBuffers() { glfwSwapBuffers(window_); }

void GlWindow::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

void GlWindow::contentScale(double& x, double& y) const {
  int fw = 0, fh = 0, ww = 0, wh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  glfwGetWindowSize(window_, &ww, &wh);
  x = ww > 0 ? double(fw) / ww : 1.0;
  y = wh > 0 ? double(fh) / wh : 1.0;
}

}  // namespace tumble::viewer
