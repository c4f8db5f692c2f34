// tumble-viewer: watch a scene, push and grab its bodies, change its settings as it runs.
//
//   tumble-viewer [SCENE] [--width W] [--height H] [--no-panel] [--draw LIST]
//                 [--frames N [--screenshot FILE.png] [--click X,Y@FRAME]...]
//
// Exit status: 0 done, 1 a scripted run's step failed, 2 bad arguments, a bad scene, no display
// or no OpenGL 3.3.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "gl_window.h"
#include "tumble/error.h"
#include "viewer_app.h"
#include "viewer_options.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    tumble::demos::CommandOptions command(
        "tumble-viewer",
        "Watch a scene, push and grab its bodies, change its settings as it runs.");
    tumble::viewer::describeViewerOptions(command);
    if (!command.parse(args)) {
      std::fputs(command.help().c_str(), stdout);
      return 0;
    }
    const tumble::viewer::ViewerOptions options = tumble::viewer::readViewerOptions(command);
    if (!tumble::viewer::displayAvailable()) {
      std::fprintf(stderr,
                   "tumble-viewer: %s; without one, `tumble run %s` runs the scene headless\n",
                   tumble::viewer::noDisplayMessage().c_str(), options.scene.c_str());
      return 2;
    }
    tumble::viewer::ViewerApp app(options);
    return app.run();
  } catch (const tumble::Error& e) {
    std::fprintf(stderr, "tumble-viewer: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tumble-viewer: %s\n", e.what());
    return 1;
  }
}
