#pragma once
// What tumble-viewer was asked to do, parsed from its command line:
//
//   tumble-viewer [SCENE] [--width W] [--height H] [--frames N] [--screenshot FILE.png]
//                 [--click X,Y@FRAME]... [--no-panel] [--draw LIST]

#include <optional>
#include <string>
#include <vector>

#include "command_options.h"
#include "debug_lines.h"

namespace tumble::viewer {

struct ScriptedClick {
  double x = 0.0, y = 0.0;  ///< pixels, origin at the top-left of the window
  int frame = 1;            ///< applied before that frame's step (frames count from 1)
};

struct ViewerOptions {
  std::string scene = "tutorial";         ///< a built-in scene's name or a .json path
  int width = 1280;                       ///< pixels
  int height = 720;                       ///< pixels
  std::optional<int> frames;              ///< run this many frames, one step each, then exit
  std::optional<std::string> screenshot;  ///< PNG of the last frame (needs --frames)
  std::vector<ScriptedClick> clicks;      ///< pushes as a left click would (needs --frames)
  bool panel = true;                      ///< --no-panel hides the ImGui panel
  DebugToggles draw;                      ///< --draw contacts,aabbs,velocities,angular,com
};

/// Declares the options tumble-viewer takes, for parsing and for --help.
void describeViewerOptions(demos::CommandOptions& command);

/// What the parsed `command` asks for; throws tumble::Error naming the option and value.
ViewerOptions readViewerOptions(const demos::CommandOptions& command);

}  // namespace tumble::viewer
