#pragma once
// One timed run: an engine, a scene, a preset and a time step.

#include <iosfwd>
#include <string>
#include <vector>

#include "bench_scene.h"
#include "engine_adapter.h"

namespace bench {

struct RunResult {
  std::string engine, scene, preset;
  double dt = 0.0;
  long steps = 0;            // steps taken (fewer than planned if the run blew up)
  std::string status;        // "ok", "exploded" or "error: <what the adapter threw>"
  double wallSeconds = 0.0;  // in step() calls only
  double simulatedSeconds = 0.0;
  Measurement measurement;
  std::vector<Figure> stages;  // mean ms per timed step in each stage the engine times itself
};

/// A body further than this from the origin has flown off (m): every scene fits in 100 m.
inline constexpr double kFlownOffDistance = 1000.0;

/// Builds `scene` in `adapter` and steps it for `duration` simulated seconds, timing the steps
/// alone; a run shorter than 50 ms is timed again (up to 5 times, unobserved) and the fastest
/// kept. Never throws for the adapter's sake: failures become the result's status.
RunResult runScene(EngineAdapter& adapter, const BenchScene& scene, const std::string& preset,
                   double dt, double duration);

/// runScene in a child process: a crash or a run past `timeLimitSeconds` becomes the status
/// ("crashed: signal 11 (Segmentation fault)", "timed out after 180 s") of an otherwise empty row.
RunResult runSceneIsolated(EngineAdapter& adapter, const BenchScene& scene,
                           const std::string& preset, double dt, double duration,
                           unsigned timeLimitSeconds);

/// A one-line form of `text` safe inside a CSV field.
std::string csvSafe(std::string text);

/// The adapter's stage timings (EngineAdapter::takeStageMilliseconds) by name; none for most.
std::vector<Figure> takeStages(EngineAdapter& adapter);

// A child's answer crosses a pipe as text: one field per line, numbers at full precision.
/// Reads one line as a number (also "inf" and "nan"); throws std::invalid_argument otherwise.
double readNumber(std::istream& in);
/// The count, then each name and value on lines of their own.
void writeFigures(std::ostream& out, const std::vector<Figure>& figures);
std::vector<Figure> readFigures(std::istream& in);

}  // namespace bench
