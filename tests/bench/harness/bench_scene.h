#pragma once
// A benchmark scene: a catalogue entry (demos/catalog) with a known answer that peers can run,
// as the bodies every engine builds and the meter that scores a run of them.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench_types.h"
#include "meter.h"

namespace bench {

using tumble::catalog::Figure;
using tumble::catalog::Measurement;
using tumble::catalog::Meter;

struct BenchScene {
  SceneSpec spec;              // spec.duration is the full run's length
  double quickDuration = 1.0;  // simulated seconds for a smoke run (--quick)
  std::string answer;          // the known answer the error is measured against, in words
  double peerTolerance = 0.0;  // the error any engine may show over quickDuration at 1/60 s
  /// A fresh meter for one run of `duration` seconds at time step `dt` (some references are
  /// sampled at dt; some figures are read over the run's last part).
  std::function<std::unique_ptr<Meter>(double dt, double duration)> makeMeter;
};

/// Every catalogue entry that has a meter and that peers can run, in the catalogue's order.
std::vector<BenchScene> allScenes();

/// The catalogue's scaling scenes (tumble::catalog::spherePile, restingSpherePile) as specs.
SceneSpec spherePile(int count);
SceneSpec restingSpherePile(int count);

}  // namespace bench
