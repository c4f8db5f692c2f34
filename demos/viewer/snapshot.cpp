#include "snapshot.h"

#include "frame_capture.h"
#include "gl_window.h"
#include "orbit_camera.h"
#include "png_writer.h"
#include "renderer.h"
#include "tumble/error.h"
#include "tumble/world.h"

namespace tumble::viewer {

struct Snapshot::Context {
  GlWindow window;
  Renderer renderer;
  FrameCapture capture;
  OrbitCamera camera;
  bool framed = false;

  Context(int width, int height)
      : window(GlWindow::Options{64, 64, "tumble --png", false, false}), capture(width, height) {}
};

Snapshot::Snapshot(int width, int height) {
  try {
    context_ = std::make_unique<Context>(width, height);
  } catch (const Error& e) {
    throw Error(std::string("--png: ") + e.what());
  }
}

Snapshot::~Snapshot() = default;

void Snapshot::frame(const World& world) {
  context_->camera.frame(world, double(context_->capture.width()) / context_->capture.height());
  context_->framed = true;
}

void Snapshot::write(const World& world, const std::filesystem::path& file) {
  if (!context_->framed) frame(world);
  FrameCapture& capture = context_->capture;
  capture.bind();
  context_->renderer.draw(world, context_->camera, DebugLines{}, capture.width(), capture.height());
  writePng(capture.read(), file);
}

}  // namespace tumble::viewer
