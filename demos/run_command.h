#pragma once
// `tumble run`: loads a scene, steps it, optionally writes CSV and a PNG of the last frame, and
// prints a summary.

#include "run_options.h"

namespace tumble::demos {

/// Returns the process exit status: 0 done, 1 the simulation, the CSV or the PNG output failed
/// (stderr names the step, or the file and the step whose rows it lacks). Bad options, bad scene
/// files, outputs that cannot be written or would overwrite the scene, and a --png without a
/// display throw tumble::Error before anything runs.
int runScene(const RunOptions& options);

}  // namespace tumble::demos
