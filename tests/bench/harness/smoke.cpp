// bench_smoke: every engine adapter built in, first over small scenes with analytic answers
// (common_checks.cpp, with every preset, then the adapter's own checks, e.g. bullet_checks.cpp),
// each result beside its answer and tolerance; then with its "default" and "accurate" presets over
// every benchmark scene of the catalogue for the scene's quick duration at 1/60 s, each run's
// error beside the scene's peer tolerance (SceneEntry::peerTolerance). Exits 1 when any check or
// run is out of tolerance or does not finish. Run by hand, not by ctest: peers are not held to
// Tumble's tests.
//
//   bench_smoke [--engines tumble,bullet,...] [--scenes a,b]
//
// --scenes names catalogue scenes and checks alike (free_fall, bullet_geometry, ...).

#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "bench_scene.h"
#include "list_argument.h"
#include "run.h"
#include "smoke_check.h"

namespace bench {
namespace {

constexpr unsigned kRunTimeLimitSeconds = 120;

std::set<std::string> listArgument(int& i, int argc, char** argv) {
  if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
  const std::vector<std::string> items = splitList(argv[++i]);
  return {items.begin(), items.end()};
}

// The checks of one engine, common ones first; returns the number of failures.
int runChecks(EngineAdapter& adapter, const smoke::EngineChecks& own,
              const std::set<std::string>& names) {
  const SceneSpec probe = smoke::scene("probe", {smoke::ground(), smoke::cone(0.5, 1.0, 1.0)});
  const std::vector<Preset> presets = adapter.presets(probe);
  for (const Preset& preset : presets)
    std::printf("  preset %s: %s\n", preset.name.c_str(), preset.description.c_str());
  std::printf("  substitutions (cone on box): %s\n", adapter.substitutions(probe).c_str());
  smoke::Checker checker(adapter.engine(), own.roundOff);
  const auto runAll = [&](const std::vector<smoke::NamedCheck>& checks) {
    for (const smoke::NamedCheck& check : checks) {
      if (!names.empty() && !names.count(check.name)) continue;
      try {
        if (!check.perPreset) check.run(adapter, "", checker);
        else
          for (const Preset& preset : presets) check.run(adapter, preset.name, checker);
      } catch (const std::exception& e) {
        checker.check("", check.name + ": " + e.what(), std::numeric_limits<double>::quiet_NaN(),
                      0.0, 0.0);
      }
    }
  };
  runAll(smoke::commonChecks());
  runAll(own.particular);
  std::printf("  %d of %d checks outside tolerance\n", checker.failures(), checker.checks());
  return checker.failures();
}

int run(int argc, char** argv) {
  std::set<std::string> engines, sceneNames;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--engines") engines = listArgument(i, argc, argv);
    else if (arg == "--scenes") sceneNames = listArgument(i, argc, argv);
    else
      throw std::invalid_argument("unknown argument '" + arg +
                                  "' (see the comment atop smoke.cpp)");
  }
  int failures = 0, checkFailures = 0, runs = 0;
  const std::map<std::string, smoke::EngineChecks> engineChecks = smoke::engineChecks();
  for (const auto& adapter : makeAdapters()) {
    if (!engines.empty() && !engines.count(adapter->engine())) continue;
    std::printf("%s %s\n", adapter->engine().c_str(), adapter->version().c_str());
    const auto own = engineChecks.find(adapter->engine());
    checkFailures +=
        runChecks(*adapter, own == engineChecks.end() ? smoke::EngineChecks{} : own->second,
                  sceneNames);
    for (const BenchScene& scene : allScenes()) {
      if (!sceneNames.empty() && !sceneNames.count(scene.spec.name)) continue;
      for (const char* preset : {"default", "accurate"}) {
        const RunResult r = runSceneIsolated(*adapter, scene, preset, smoke::kDt,
                                             scene.quickDuration, kRunTimeLimitSeconds);
        const double error = r.measurement.error;
        const bool ok = r.status == "ok" && std::isfinite(error) && error <= scene.peerTolerance;
        ++runs;
        if (!ok) ++failures;
        std::printf("  %-9s %-12s %-18s %12.4g %-5s <= %-8.3g %s%s\n", preset,
                    scene.spec.name.c_str(), r.measurement.errorName.c_str(), error,
                    r.measurement.errorUnit.c_str(), scene.peerTolerance, ok ? "ok" : "FAIL",
                    r.status == "ok" ? "" : (" (" + r.status + ")").c_str());
      }
    }
  }
  std::printf("%d check(s) and %d of %d runs outside tolerance\n", checkFailures, failures, runs);
  return failures == 0 && checkFailures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) {
  try {
    return bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_smoke: %s\n", e.what());
    return 2;
  }
}
