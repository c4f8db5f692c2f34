#pragma once
// What `tumble run` was asked to do, parsed from the command line.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "command_options.h"
#include "setting_flags.h"
#include "tumble/scene.h"

namespace tumble::demos {

struct RunOptions {
  std::string scene;                   ///< a built-in scene's name or a path to a .json file
  std::optional<std::int64_t> steps;   ///< --steps N
  std::optional<double> seconds;       ///< --seconds T
  std::optional<std::string> csvFile;  ///< --csv FILE
  std::int64_t every = 1;              ///< --every K: CSV rows every K steps
  std::optional<double> dt;            ///< --dt DT, s
  std::optional<std::string> pngFile;  ///< --png FILE: the final frame, rendered offscreen
  /// --substeps N, --solver NAME, ...: one flag per world setting (setting_flags.h)
  std::vector<SettingOverride> settings;
};

/// Declares the options `tumble run` takes, for parsing and for --help.
void describeRunOptions(CommandOptions& command);

/// What the parsed `command` asks for; throws tumble::Error naming the option and value.
RunOptions readRunOptions(const CommandOptions& command);

/// The scene with the command line's overrides applied (dt and the world settings).
Scene applyOverrides(Scene scene, const RunOptions& options);

/// How many steps the run takes: --steps, or --seconds (or the scene's duration) over dt. More
/// than a billion throws tumble::Error naming the options given, or the scene's values if none.
std::int64_t stepCount(const Scene& scene, const RunOptions& options);

}  // namespace tumble::demos
