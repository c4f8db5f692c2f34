#include "viewer_options.h"

#include <algorithm>
#include <array>

#include "../command_args.h"
#include "tumble/error.h"

namespace tumble::viewer {

const char* const kViewerUsage =
    "usage: tumble-viewer [SCENE] [--width W] [--height H] [--no-panel] [--draw LIST]\n"
    "                     [--frames N [--screenshot FILE.png] [--click X,Y@FRAME]...]\n"
    "SCENE is a built-in scene's name (default tutorial) or a path to a .json scene file.\n"
    "--frames N runs N frames of one physics step each and exits; --screenshot writes the last\n"
    "frame as a PNG; --click pushes the body under pixel X,Y (from the top-left) before step\n"
    "FRAME, as a left click does, and prints what it hit. --draw turns overlays on from the\n"
    "start: a comma-separated list of contacts, aabbs, velocities, angular, com.\n";

namespace {

using demos::badValue;

constexpr std::array<demos::OptionSpec, 7> kOptions = {{{"--width", "W"},
                                                        {"--height", "H"},
                                                        {"--no-panel", ""},
                                                        {"--draw", "LIST"},
                                                        {"--frames", "N"},
                                                        {"--screenshot", "FILE.png"},
                                                        {"--click", "X,Y@FRAME", true}}};

// The viewer's sizes and counts are ints; bounds within int's range keep the narrowing exact.
int wholeNumber(const std::string& flag, std::string_view text, int low, int high) {
  return static_cast<int>(demos::wholeNumber(flag, text, low, high));
}

double number(const std::string& flag, const std::string& whole, std::string_view text) {
  const std::optional<double> value = demos::finiteNumber(text);
  if (!value) badValue(flag, whole, "expected X,Y@FRAME with numbers X and Y");
  return *value;
}

ScriptedClick parseClick(const std::string& flag, const std::string& text) {
  const std::size_t comma = text.find(',');
  const std::size_t at = text.find('@');
  if (comma == std::string::npos || at == std::string::npos || at < comma) {
    badValue(flag, text, "expected X,Y@FRAME, e.g. 640,360@10");
  }
  ScriptedClick click;
  click.x = number(flag, text, std::string_view(text).substr(0, comma));
  click.y = number(flag, text, std::string_view(text).substr(comma + 1, at - comma - 1));
  click.frame = wholeNumber(flag, text.substr(at + 1), 1, 1'000'000'000);
  return click;
}

DebugToggles parseOverlays(const std::string& flag, const std::string& text) {
  DebugToggles toggles;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    if (name == "contacts") toggles.contacts = true;
    else if (name == "aabbs") toggles.aabbs = true;
    else if (name == "velocities") toggles.velocities = true;
    else if (name == "angular") toggles.angularVelocities = true;
    else if (name == "com") toggles.centresOfMass = true;
    else badValue(flag, text, "unknown overlay \"" + name + "\"; use contacts, aabbs, velocities, angular, com");
    start = comma + 1;
  }
  return toggles;
}

}  // namespace

ViewerOptions parseViewerOptions(const std::vector<std::string>& args) {
  ViewerOptions options;
  bool haveScene = false;
  demos::OptionReader reader("tumble-viewer", kOptions);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (demos::takeScene(arg, options.scene, haveScene)) continue;
    const std::string value = reader.read(args, i);
    if (arg == "--no-panel") options.panel = false;
    else if (arg == "--width") options.width = wholeNumber(arg, value, 64, 8192);
    else if (arg == "--height") options.height = wholeNumber(arg, value, 64, 8192);
    else if (arg == "--frames") options.frames = wholeNumber(arg, value, 1, 1'000'000'000);
    else if (arg == "--screenshot") options.screenshot = value;
    else if (arg == "--click") options.clicks.push_back(parseClick(arg, value));
    else if (arg == "--draw") options.draw = parseOverlays(arg, value);
  }
  if (!options.frames && (options.screenshot || !options.clicks.empty())) {
    throw Error("--screenshot, --click: need --frames N (they belong to a scripted run)");
  }
  for (const ScriptedClick& click : options.clicks) {
    if (click.frame > *options.frames) {
      throw Error("--click = ...@" + std::to_string(click.frame) + ": after the last frame (--frames " +
                  std::to_string(*options.frames) + ")");
    }
  }
  return options;
}

}  // namespace tumble::viewer
