#include "scaling.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "bench_scene.h"
#include "isolated.h"
#include "run.h"

namespace bench {

namespace {

// Steps, ms per step and the stages, one field a line: the child's answer.
std::string timeCount(EngineAdapter& adapter, const ScalingPlan& plan, int count) {
  using Clock = std::chrono::steady_clock;
  adapter.build(restingSpherePile(count), "default", plan.dt);
  const int timed = plan.timedSteps(count);
  for (int i = 0; i < plan.settleSteps; ++i) adapter.step();
  adapter.takeStageMilliseconds();  // the settle steps' stages are not timed either
  Clock::duration stepping{};
  for (int i = 0; i < timed; ++i) {
    const Clock::time_point start = Clock::now();
    adapter.step();
    stepping += Clock::now() - start;
  }
  std::ostringstream out;
  out.precision(17);
  out << timed << '\n' << 1e3 * std::chrono::duration<double>(stepping).count() / timed << '\n';
  writeFigures(out, takeStages(adapter));
  return out.str();
}

}  // namespace

std::vector<ScalingPoint> runScaling(EngineAdapter& adapter, const ScalingPlan& plan) {
  std::vector<ScalingPoint> points;
  for (int count : plan.counts) {
    ScalingPoint point;
    point.engine = adapter.engine();
    point.bodies = count;
    point.status = "ok";
    const ChildOutcome child =
        runInChild([&] { return timeCount(adapter, plan, count); }, plan.timeLimitSeconds);
    if (child.ok) {
      std::istringstream in(child.text);
      try {
        point.steps = static_cast<long>(readNumber(in));
        point.msPerStep = readNumber(in);
        point.stages = readFigures(in);
      } catch (const std::exception&) {
        point.status = "error: unreadable result";
      }
    } else {
      point.status = csvSafe(child.failure);
    }
    std::cerr << "scaling " << point.engine << " " << count << " bodies: " << point.msPerStep
              << " ms/step " << point.status << "\n";
    points.push_back(point);
  }
  return points;
}

}  // namespace bench
