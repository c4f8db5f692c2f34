#pragma once
// Offscreen pictures of a world for the headless `tumble run --png`: a hidden window supplies the
// OpenGL context, the viewer's renderer draws the world from the camera the viewer would start
// with. Built without the viewer's libraries, constructing one throws tumble::Error saying so.

#include <filesystem>
#include <memory>

namespace tumble {
class World;
}

namespace tumble::viewer {

class Snapshot {
public:
  /// Opens the hidden context now, so that a missing display is reported before a long run.
  /// Throws tumble::Error when there is no display or no OpenGL 3.3 context.
  Snapshot(int width, int height);
  ~Snapshot();
  Snapshot(const Snapshot&) = delete;
  Snapshot& operator=(const Snapshot&) = delete;

  /// Points the camera at `world` as the viewer does when it opens a scene. `write` does it
  /// itself if this was never called.
  void frame(const World& world);
  /// Renders `world` and writes it as a PNG; throws tumble::Error if the file cannot be written.
  void write(const World& world, const std::filesystem::path& file);

private:
  struct Context;
  std::unique_ptr<Context> context_;
};

}  // namespace tumble::viewer
