// tumble_bench: speed against error for Tumble and the peer engines built in, on named scenes
// with known answers, over a sweep of time steps and presets (docs/benchmarks.md).
//
//   tumble_bench [--engines tumble,bullet,...] [--scenes a,b] [--dts 30,60,120,240]
//                [--quick] [--scaling] [--no-scenes] [--csv FILE]
//
// --dts are steps per second. "default" and "accurate" presets run at every dt; sweep presets at
// 1/60 s only (or the coarsest dt given when 60 is not among them). Each run is a child process:
// a crash, a hang past 90 s, or a run over 20 s leaves that preset's finer dts out, and an
// engine past 180 s on one scene runs none of its remaining presets there (all recorded as
// skipped). --quick runs the default preset at 1/60 s over short durations (and a small scaling
// run). The CSV's siblings FILE-scaling.csv and FILE-info.csv hold the scaling points and the
// versions, presets and substitutions. Rows of an engine that times the stages of its own step
// (Tumble) carry a stage_<name>_ms column per stage: the mean over the timed steps.

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "bench_scene.h"
#include "csv_output.h"
#include "list_argument.h"
#include "run.h"
#include "scaling.h"

namespace bench {
namespace {

struct Options {
  std::set<std::string> engines, scenes;  // empty: all
  std::vector<int> rates{30, 60, 120, 240};
  bool quick = false, scaling = false, scenesOn = true;
  std::string csv = "bench.csv";
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--engines") {
      for (const std::string& e : splitList(value())) o.engines.insert(e);
    } else if (arg == "--scenes") {
      for (const std::string& s : splitList(value())) o.scenes.insert(s);
    } else if (arg == "--dts") {
      o.rates.clear();
      for (const std::string& r : splitList(value())) o.rates.push_back(std::stoi(r));
    } else if (arg == "--quick") {
      o.quick = true;
    } else if (arg == "--scaling") {
      o.scaling = true;
    } else if (arg == "--no-scenes") {
      o.scenesOn = false;
    } else if (arg == "--csv") {
      o.csv = value();
    } else {
      throw std::invalid_argument("unknown argument '" + arg + "' (see the comment atop main.cpp)");
    }
  }
  if (o.quick) o.rates = {60};
  std::sort(o.rates.begin(), o.rates.end());  // coarse to fine: see kFinerStepsBudgetSeconds
  if (o.rates.empty()) throw std::invalid_argument("--dts lists no rate");
  for (int r : o.rates)
    if (r <= 0) throw std::invalid_argument("--dts takes positive steps per second");
  return o;
}

// Budgets that keep the whole sweep within minutes whatever an engine does. A run past the
// limit is ended; halving dt doubles a run's cost, so a preset whose run took longer than the
// second budget is not run at finer steps; an engine that has spent the third on one scene runs
// no more of that scene's presets.
constexpr unsigned kRunTimeLimitSeconds = 90;
constexpr double kFinerStepsBudgetSeconds = 20.0;
constexpr double kSceneBudgetSeconds = 180.0;

bool sweepsAllSteps(const std::string& preset) {
  return preset == "default" || preset == "accurate";
}

int run(const Options& o) {
  std::vector<std::unique_ptr<EngineAdapter>> adapters;
  for (auto& adapter : makeAdapters())
    if (o.engines.empty() || o.engines.count(adapter->engine()))
      adapters.push_back(std::move(adapter));
  for (const std::string& name : o.engines) {
    bool found = false;
    for (const auto& a : adapters) found = found || a->engine() == name;
    if (!found) std::cerr << "tumble_bench: engine '" << name << "' is not built in; left out\n";
  }
  std::vector<BenchScene> scenes;
  for (BenchScene& scene : allScenes())
    if (o.scenes.empty() || o.scenes.count(scene.spec.name)) scenes.push_back(std::move(scene));
  if (!o.scenesOn) scenes.clear();

  CsvOutput out(o.csv, adapters);
  out.writeInfo(adapters, scenes);
  const int sweepRate = [&] {
    for (int r : o.rates)
      if (r == 60) return 60;
    return o.rates.front();
  }();
  const auto begin = std::chrono::steady_clock::now();
  for (const BenchScene& scene : scenes) {
    const double duration = o.quick ? scene.quickDuration : scene.spec.duration;
    for (const auto& adapter : adapters) {
      double sceneSeconds = 0.0;
      for (const Preset& preset : adapter->presets(scene.spec)) {
        if (o.quick && preset.name != "default") continue;
        std::string skipReason;
        if (sceneSeconds > kSceneBudgetSeconds)
          skipReason = "skipped: this engine's budget for the scene was spent";
        for (int rate : o.rates) {
          if (!sweepsAllSteps(preset.name) && rate != sweepRate) continue;
          RunResult r;
          if (!skipReason.empty()) {
            r.engine = adapter->engine();
            r.scene = scene.spec.name;
            r.preset = preset.name;
            r.dt = 1.0 / rate;
            r.status = skipReason;
            r.measurement.error = std::numeric_limits<double>::quiet_NaN();
          } else {
            const auto start = std::chrono::steady_clock::now();
            r = runSceneIsolated(*adapter, scene, preset.name, 1.0 / rate, duration,
                                 kRunTimeLimitSeconds);
            sceneSeconds +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (r.status.rfind("timed out", 0) == 0 || r.status.rfind("crashed", 0) == 0)
              skipReason = "skipped: " + r.status + " at a coarser dt";
            else if (r.wallSeconds > kFinerStepsBudgetSeconds)
              skipReason = "skipped: over the time budget at a coarser dt";
          }
          out.write(r);
          std::cerr << r.engine << " " << r.scene << " " << r.preset << " 1/" << rate << ": "
                    << r.measurement.errorName << " " << r.measurement.error << " "
                    << r.measurement.errorUnit << ", "
                    << 1e3 * r.wallSeconds / std::max(r.steps, 1L) << " ms/step, " << r.status
                    << "\n";
        }
      }
    }
  }
  if (o.scaling) {
    ScalingPlan plan;
    if (o.quick) {
      plan.counts = {100, 1000};
    }
    for (const auto& adapter : adapters)
      for (const ScalingPoint& p : runScaling(*adapter, plan)) out.write(p);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::cerr << "tumble_bench: done in " << seconds << " s\n";
  return 0;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) {
  try {
    return bench::run(bench::parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "tumble_bench: " << e.what() << "\n";
    return 2;
  }
}
