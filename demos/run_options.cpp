#include "run_options.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

#include "command_args.h"
#include "tumble/error.h"

namespace tumble::demos {
namespace {

// No run is meant to be longer; beyond it a typo (a time in milliseconds) is the likely cause.
constexpr std::int64_t kMaxSteps = 1'000'000'000;

// Six significant digits: what a person typed reads back as typed ("1e-300", "0.01").
std::string brief(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

double positiveNumber(const std::string& flag, const std::string& text) {
  const std::optional<double> value = finiteNumber(text);
  if (!value) badValue(flag, text, "not a number");
  if (*value <= 0.0) badValue(flag, text, "must be greater than zero");
  return *value;
}

}  // namespace

void describeRunOptions(CommandOptions& options) {
  options.positional("SCENE",
                     "a built-in scene's name (see tumble list) or a path to a .json scene file",
                     true);
  options.option("--steps", "N", "run N steps (0 or more)");
  options.option("--seconds", "T", "run round(T / dt) steps; without either, the scene's duration");
  options.option("--dt", "DT", "the step, s (replaces the scene's dt; greater than 0, at most 1)");
  options.option("--csv", "FILE", "write a row per body and step to FILE");
  options.option("--every", "K", "a CSV row per body every K steps (default 1)");
  options.option("--png", "FILE", "render the final frame offscreen (needs a display, e.g. Xvfb)");
  addSettingFlags(options);
}

RunOptions readRunOptions(const CommandOptions& command) {
  RunOptions options;
  if (const auto scene = command.positionalWord()) {
    options.scene = *scene;
  } else {
    throw Error("scene: missing (tumble run SCENE ...; tumble list shows them)");
  }
  if (const auto text = command.value("--steps"))
    options.steps = wholeNumber("--steps", *text, 0, kMaxSteps);
  if (const auto text = command.value("--seconds"))
    options.seconds = positiveNumber("--seconds", *text);
  if (const auto text = command.value("--csv")) options.csvFile = *text;
  if (const auto text = command.value("--png")) options.pngFile = *text;
  if (const auto text = command.value("--every"))
    options.every = wholeNumber("--every", *text, 1, kMaxSteps);
  if (const auto text = command.value("--dt")) {
    options.dt = positiveNumber("--dt", *text);
    if (*options.dt > kMaxTimeStep) {
      badValue("--dt", *text, "must be at most " + std::to_string(kMaxTimeStep) + " s");
    }
  }
  options.settings = settingOverrides(command);
  if (options.steps && options.seconds) throw Error("--steps, --seconds: give at most one of them");
  return options;
}

Scene applyOverrides(Scene scene, const RunOptions& options) {
  if (options.dt) scene.dt = *options.dt;
  for (const SettingOverride& change : options.settings) change(scene.settings);
  return scene;
}

std::int64_t stepCount(const Scene& scene, const RunOptions& options) {
  if (options.steps) return *options.steps;
  const double seconds = options.seconds.value_or(scene.duration);
  const double steps = std::round(seconds / scene.dt);
  if (steps <= double(kMaxSteps)) return static_cast<std::int64_t>(steps);
  // Name what was typed; what was not comes from the scene file.
  std::string cause;
  if (options.seconds && options.dt) {
    cause = "--seconds = " + brief(seconds) + ", --dt = " + brief(scene.dt) + ": together";
  } else if (options.seconds) {
    cause = "--seconds = " + brief(seconds) + ": at the scene's dt of " + brief(scene.dt) + " s";
  } else if (options.dt) {
    cause = "--dt = " + brief(scene.dt) + ": over the scene's duration of " + brief(seconds) + " s";
  } else {
    cause = "scene duration = " + brief(seconds) + " s, dt = " + brief(scene.dt) + " s: together";
  }
  throw Error(cause + " that is " + (std::isfinite(steps) ? brief(steps) : "more than 1e308") +
              " steps, more than the limit of " + std::to_string(kMaxSteps) +
              " (--steps N sets the count itself)");
}

}  // namespace tumble::demos
