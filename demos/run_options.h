#pragma once
// What `tumble run` was asked to do, parsed from the command line.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tumble/scene.h"

namespace tumble::demos {

struct RunOptions {
  std::string scene;                   ///< a built-in scene's name or a path to a .json file
  std::optional<std::int64_t> steps;   ///< --steps N
  std::optional<double> seconds;       ///< --seconds T
  std::optional<std::string> csvFile;  ///< --csv FILE
  std::int64_t every = 1;              ///< --every K: CSV rows every K steps
  std::optional<double> dt;            ///< --dt DT, s
  std::optional<AngularIntegrator> integrator;
  std::optional<ContactSolver> solver;
  std::optional<int> substeps;
  std::optional<int> iterations;
  std::optional<int> threads;          ///< --threads N: 0 every core, 1 none (same states)
  std::optional<std::string> pngFile;  ///< --png FILE: the final frame, rendered offscreen
};

/// Parses the arguments after "run"; throws tumble::Error naming the option and value. An
/// unknown option, an option given twice, and an option followed by another option instead of
/// its value are refused too.
RunOptions parseRunOptions(const std::vector<std::string>& args);

/// The scene with the command line's overrides applied (dt, integrator, solver, ...).
Scene applyOverrides(Scene scene, const RunOptions& options);

/// How many steps the run takes: --steps, or --seconds (or the scene's duration) over dt. More
/// than a billion throws tumble::Error naming the options given, or the scene's values if none.
std::int64_t stepCount(const Scene& scene, const RunOptions& options);

}  // namespace tumble::demos
