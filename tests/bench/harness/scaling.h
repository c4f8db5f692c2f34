#pragma once
// Cost per step against body count: spheres poured into a box sized to the count.

#include <algorithm>
#include <vector>

#include "csv_output.h"
#include "engine_adapter.h"

namespace bench {

struct ScalingPlan {
  std::vector<int> counts{100, 300, 1000, 3000, 10000, 30000, 100000};
  double dt = 1.0 / 60.0;
  int settleSteps = 10;  // untimed: the layers close their 5 mm gaps and touch
  /// Bigger piles are timed over fewer steps: a 100,000-body step can take seconds.
  int timedSteps(int count) const { return std::clamp(20000 / count, 5, 20); }
  unsigned timeLimitSeconds = 120;  // per count; past it the point is recorded as timed out
};

/// Runs every count on `adapter` with its default preset, each in a child process.
std::vector<ScalingPoint> runScaling(EngineAdapter& adapter, const ScalingPlan& plan);

}  // namespace bench
