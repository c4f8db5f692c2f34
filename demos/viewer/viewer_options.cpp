#include "viewer_options.h"

#include <algorithm>

#include "command_args.h"
#include "tumble/error.h"

namespace tumble::viewer {

namespace {

using demos::badValue;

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
    else
      badValue(flag, text,
               "unknown overlay \"" + name + "\"; use contacts, aabbs, velocities, angular, com");
    start = comma + 1;
  }
  return toggles;
}

}  // namespace

void describeViewerOptions(demos::CommandOptions& options) {
  options.positional("SCENE",
                     "a built-in scene's name (default tutorial) or a path to a .json scene file",
                     false);
  options.option("--width", "W", "window width, pixels (64 to 8192)");
  options.option("--height", "H", "window height, pixels (64 to 8192)");
  options.toggle("--no-panel", "hide the panel");
  options.option("--draw", "LIST",
                 "overlays on from the start: a comma-separated list of contacts, aabbs, "
                 "velocities, angular, com");
  options.option("--frames", "N", "run N frames of one physics step each, then exit");
  options.option("--screenshot", "FILE.png", "write the last frame as a PNG (needs --frames)");
  options.option(
      "--click", "X,Y@FRAME",
      "push the body under pixel X,Y (from the top-left) before step FRAME, as a left click "
      "does, and print what it hit (needs --frames)",
      true);
}

ViewerOptions readViewerOptions(const demos::CommandOptions& command) {
  ViewerOptions options;
  if (const auto scene = command.positionalWord()) options.scene = *scene;
  if (command.value("--no-panel")) options.panel = false;
  if (const auto text = command.value("--width"))
    options.width = wholeNumber("--width", *text, 64, 8192);
  if (const auto text = command.value("--height"))
    options.height = wholeNumber("--height", *text, 64, 8192);
  if (const auto text = command.value("--frames")) {
    options.frames = wholeNumber("--frames", *text, 1, 1'000'000'000);
  }
  if (const auto text = command.value("--screenshot")) options.screenshot = *text;
  for (const std::string& text : command.values("--click"))
    options.clicks.push_back(parseClick("--click", text));
  if (const auto text = command.value("--draw")) options.draw = parseOverlays("--draw", *text);
  if (!options.frames && (options.screenshot || !options.clicks.empty())) {
    throw Error("--screenshot, --click: need --frames N (they belong to a scripted run)");
  }
  for (const ScriptedClick& click : options.clicks) {
    if (click.frame > *options.frames) {
      throw Error("--click = ...@" + std::to_string(click.frame) +
                  ": after the last frame (--frames " + std::to_string(*options.frames) + ")");
    }
  }
  return options;
}

}  // namespace tumble::viewer
