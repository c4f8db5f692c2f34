#include "run_options.h"

#include <algorithm>
#include <array>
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

// Every option takes a value; `value` is what the usage calls it.
constexpr std::array<OptionSpec, 11> kOptions = {{{"--steps", "N"},
                                                  {"--seconds", "T"},
                                                  {"--dt", "DT"},
                                                  {"--csv", "FILE"},
                                                  {"--every", "K"},
                                                  {"--png", "FILE"},
                                                  {"--integrator", "NAME"},
                                                  {"--solver", "NAME"},
                                                  {"--substeps", "N"},
                                                  {"--iterations", "N"},
                                                  {"--threads", "N"}}};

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

template <typename Enum>
Enum named(const std::string& flag, const std::string& text,
           std::optional<Enum> (*lookup)(std::string_view), const char* choices) {
  if (const auto value = lookup(text)) return *value;
  badValue(flag, text, std::string("unknown; use ") + choices);
}

}  // namespace

RunOptions parseRunOptions(const std::vector<std::string>& args) {
  RunOptions options;
  bool haveScene = false;
  OptionReader reader("tumble run", kOptions);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (takeScene(arg, options.scene, haveScene)) continue;
    const std::string value = reader.read(args, i);
    if (arg == "--steps") options.steps = wholeNumber(arg, value, 0, kMaxSteps);
    else if (arg == "--seconds") options.seconds = positiveNumber(arg, value);
    else if (arg == "--csv") options.csvFile = value;
    else if (arg == "--png") options.pngFile = value;
    else if (arg == "--every") options.every = wholeNumber(arg, value, 1, kMaxSteps);
    else if (arg == "--dt") {
      options.dt = positiveNumber(arg, value);
      if (*options.dt > kMaxTimeStep) {
        badValue(arg, value, "must be at most " + std::to_string(kMaxTimeStep) + " s");
      }
    } else if (arg == "--integrator") {
      options.integrator = named(arg, value, integratorFromName,
                                 "tutorial, implicit_gyroscopic, symplectic2 or symplectic4");
    } else if (arg == "--solver") {
      options.solver = named(arg, value, solverFromName, "sequential_impulse or soft_step");
    } else if (arg == "--substeps") {
      options.substeps = static_cast<int>(wholeNumber(arg, value, 1, kMaxSubsteps));
    } else if (arg == "--iterations") {
      options.iterations = static_cast<int>(wholeNumber(arg, value, 1, 1000));
    } else if (arg == "--threads") {
      options.threads = static_cast<int>(wholeNumber(arg, value, 0, collision::kMaxThreads));
    }
  }
  if (!haveScene) throw Error("scene: missing (tumble run SCENE ...; tumble list shows them)");
  if (options.steps && options.seconds) throw Error("--steps, --seconds: give at most one of them");
  return options;
}

Scene applyOverrides(Scene scene, const RunOptions& options) {
  if (options.dt) scene.dt = *options.dt;
  if (options.integrator) scene.settings.angularIntegrator = *options.integrator;
  if (options.solver) scene.settings.contactSolver = *options.solver;
  if (options.substeps) scene.settings.substeps = *options.substeps;
  if (options.iterations) scene.settings.iterations = *options.iterations;
  if (options.threads) scene.settings.threads = *options.threads;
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
