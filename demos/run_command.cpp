#include "run_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "csv_recorder.h"
#include "output_files.h"
#include "progress_bar.h"
#include "scene_files.h"
#include "terminal_text.h"
#include "tumble/enum_names.h"
#include "tumble/scene.h"
#include "viewer/snapshot.h"

namespace tumble::demos {
namespace {

// The size of `--png` pictures, pixels: the viewer's default window.
constexpr int kPngWidth = 1280;
constexpr int kPngHeight = 720;

struct Totals {
  double energy;
  Vec3 momentum, angularMomentum;
};

Totals totals(const World& world) {
  return {world.kineticEnergy(), world.linearMomentum(), world.angularMomentum()};
}

void printVector(const char* label, const Vec3& v) {
  // Sums and products of finite values can overflow (the angular momentum of a body spinning
  // near the largest double); NaN or inf components would say nothing about why.
  if (!v.allFinite()) {
    std::printf("  %-24s overflows a double\n", label);
    return;
  }
  std::printf("  %-24s (%+.9f, %+.9f, %+.9f)\n", label, v.x(), v.y(), v.z());
}

// Counts how often the first dynamic body's local y axis turns against where it started: for
// the dzhanibekov box (spun about y, its intermediate axis) that is the number of flips.
class AxisReversals {
public:
  explicit AxisReversals(const World& world) {
    for (const BodyId id : world.bodyIds()) {
      if (world.body(id).isDynamic()) {
        id_ = id;
        start_ = axis(world);
        break;
      }
    }
  }
  void update(const World& world) {
    if (!id_) return;
    const bool nowAligned = start_.dot(axis(world)) > 0.0;
    if (nowAligned != aligned_) ++count_;
    aligned_ = nowAligned;
  }
  void print(const World& world) const {
    if (id_) {
      std::printf("  '%s' local y axis reversals %d\n", printable(world.body(*id_).name()).c_str(),
                  count_);
    }
  }

private:
  Vec3 axis(const World& world) const { return world.body(*id_).orientation() * Vec3::UnitY(); }
  std::optional<BodyId> id_;
  Vec3 start_ = Vec3::UnitY();
  bool aligned_ = true;
  int count_ = 0;
};

// Below this fraction of the end value a start value is rounding noise or nothing at all, and a
// change relative to it says nothing.
constexpr double kNegligibleStart = 1e-12;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Why a change relative to `start` would mean nothing, or empty when it means something.
std::string noRelativeChange(double start, double end) {
  if (start == 0.0) return "it starts at 0";
  if (std::abs(start) <= kNegligibleStart * std::abs(end)) return "it starts at nearly 0";
  return "";
}

// A scalar's change from `start` to `end`: absolute, and relative where that means something.
std::string describeChange(double start, double end, const char* unit, const char* what) {
  if (!std::isfinite(start) || !std::isfinite(end)) {
    return std::string("change undefined: ") + what + " overflows a double";
  }
  const std::string change = format("change %+.3e ", end - start) + unit;
  if (const std::string why = noRelativeChange(start, end); !why.empty()) {
    return change + "; relative change undefined: " + why;
  }
  return change + format(", relative change %+.3e", (end - start) / std::abs(start));
}

// The same for the angular momentum, by the norm of its change.
std::string describeChange(const Vec3& start, const Vec3& end) {
  // stableNorm: the squares of finite components can overflow where the norm does not.
  const double l0 = start.stableNorm(), l = end.stableNorm(), change = (end - start).stableNorm();
  if (!std::isfinite(l0) || !std::isfinite(l) || !std::isfinite(change)) {
    return "undefined: the angular momentum overflows a double";
  }
  const std::string absolute = format("%.3e N m s", change);
  if (const std::string why = noRelativeChange(l0, l); !why.empty()) {
    return absolute + "; |L - L0| / |L0| undefined: " + why;
  }
  return absolute + format(", |L - L0| / |L0| %.3e", change / l0);
}

void printSummary(const Scene& scene, const World& world, std::int64_t steps, double stepSeconds,
                  const Totals& start, const Totals& end, const AxisReversals& reversals) {
  const WorldSettings& s = world.settings();
  std::printf("scene %s: %s\n", printable(scene.name).c_str(),
              printable(scene.description).c_str());
  std::printf("  bodies %zu, steps %lld of %.6f s (%.3f s simulated)\n", world.bodyCount(),
              static_cast<long long>(steps), scene.dt, world.time());
  std::printf("  integrator %s, solver %s, substeps %d, iterations %d\n",
              std::string(nameOf(s.angularIntegrator)).c_str(),
              std::string(nameOf(s.contactSolver)).c_str(), s.substeps, s.iterations);
  const std::string threads =
      s.threads == 0 ? std::string("every core") : std::to_string(s.threads);
  std::printf("  cost                     %.4f ms per step (threads: %s)\n",
              steps ? 1e3 * stepSeconds / double(steps) : 0.0, threads.c_str());
  std::printf("  kinetic energy           %.12f J -> %.12f J (%s)\n", start.energy, end.energy,
              describeChange(start.energy, end.energy, "J", "the energy").c_str());
  printVector("linear momentum start", start.momentum);
  printVector("linear momentum end", end.momentum);
  printVector("angular momentum start", start.angularMomentum);
  printVector("angular momentum end", end.angularMomentum);
  std::printf("  |L - L0|                 %s\n",
              describeChange(start.angularMomentum, end.angularMomentum).c_str());
  reversals.print(world);
  // Only a handful of bodies fit on a screen; the CSV has them all.
  constexpr std::size_t kListed = 12;
  const std::vector<BodyId> ids = world.bodyIds();
  for (std::size_t i = 0; i < ids.size() && i < kListed; ++i) {
    const Body& b = world.body(ids[i]);
    std::printf("  %-14s x (%+.4f, %+.4f, %+.4f)  w (%+.4f, %+.4f, %+.4f) rad/s\n",
                printable(b.name()).c_str(), b.position().x(), b.position().y(), b.position().z(),
                b.angularVelocity().x(), b.angularVelocity().y(), b.angularVelocity().z());
  }
  if (ids.size() > kListed) std::printf("  ... and %zu more bodies\n", ids.size() - kListed);
}

// What the world's steps left out (tumble::StepWarnings), told once a kind at the end of the run:
// a run that missed contacts must say so even when it exits 0.
class WarningLog {
public:
  void update(const World& world, std::int64_t step) {
    const StepWarnings& w = world.warnings();
    note(pairs_, w.pairsLimited, step);
    note(manifolds_, w.manifoldsLimited, step);
    note(fast_, w.fastBodies > 0, step);
    if (w.fastBodies > 0 && w.fastestSpeed > fastestSpeed_) {
      fastestSpeed_ = w.fastestSpeed;
      fastestName_ = world.body(w.fastestBody).name();
    }
  }

  void print() const {
    if (pairs_.steps > 0) {
      std::fprintf(stderr,
                   "tumble: warning: %lld steps (the first: step %lld) reached the budget of "
                   "candidate pairs (%zu per body, at least %zu); some overlapping pairs went "
                   "unexamined\n",
                   pairs_.steps, pairs_.first, collision::kPairBudgetPerCollider,
                   collision::kMinPairBudget);
    }
    if (manifolds_.steps > 0) {
      std::fprintf(stderr,
                   "tumble: warning: %lld steps (the first: step %lld) reached the budget of "
                   "contact manifolds (%zu per body, at least %zu); some contacts were left "
                   "out\n",
                   manifolds_.steps, manifolds_.first, collision::kManifoldBudgetPerCollider,
                   collision::kMinManifoldBudget);
    }
    if (fast_.steps > 0) {
      std::fprintf(stderr,
                   "tumble: warning: %lld steps (the first: step %lld) had bodies faster than "
                   "the speculative margin covers, which may pass through thin bodies (fastest: "
                   "'%s' at %.6g m/s)\n",
                   fast_.steps, fast_.first, printable(fastestName_).c_str(), fastestSpeed_);
    }
  }

private:
  struct Seen {
    long long steps = 0;
    long long first = 0;
  };
  static void note(Seen& seen, bool happened, std::int64_t step) {
    if (!happened) return;
    if (seen.steps++ == 0) seen.first = static_cast<long long>(step);
  }

  Seen pairs_, manifolds_, fast_;
  double fastestSpeed_ = 0.0;
  std::string fastestName_;
};

}  // namespace

int runScene(const RunOptions& options) {
  const std::filesystem::path sceneFile = resolveScene(options.scene);
  const Scene scene = applyOverrides(loadScene(sceneFile), options);
  const std::int64_t steps = stepCount(scene, options);
  std::vector<OutputFile> outputs;
  if (options.csvFile) outputs.push_back({"--csv", *options.csvFile});
  if (options.pngFile) outputs.push_back({"--png", *options.pngFile});
  checkOutputFiles({sceneFile}, outputs);
  const std::unique_ptr<World> world = buildWorld(scene);
  // Opened before the run so that a missing display costs nothing; framed on the first pose,
  // as the viewer frames a scene when it opens it.
  std::optional<viewer::Snapshot> snapshot;
  if (options.pngFile) {
    snapshot.emplace(kPngWidth, kPngHeight);
    snapshot->frame(*world);
  }
  std::optional<CsvRecorder> csv;
  if (options.csvFile) csv.emplace(*options.csvFile);

  const std::string label = scene.name.empty() ? sceneFile.string() : scene.name;
  const Totals start = totals(*world);
  AxisReversals reversals(*world);
  WarningLog warnings;
  double stepSeconds = 0.0;
  try {
    if (csv) csv->record(*world, 0);
    ProgressBar progress(steps);
    for (std::int64_t i = 1; i <= steps; ++i) {
      const auto before = std::chrono::steady_clock::now();
      try {
        world->step(scene.dt);
      } catch (const Error& e) {
        // The world refused step i and is as it was after step i - 1.
        progress.finish();
        std::fprintf(stderr, "tumble: %s: step %lld: %s\n", printable(label).c_str(),
                     static_cast<long long>(i), printable(e.what()).c_str());
        return 1;
      }
      stepSeconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
      reversals.update(*world);
      warnings.update(*world, i);
      if (csv && (i % options.every == 0 || i == steps)) csv->record(*world, i);
      progress.update(i);
    }
    progress.finish();
    if (csv) csv->close();
  } catch (const Error& e) {
    // The CSV's own messages name the file and the step whose rows did not reach it.
    std::fprintf(stderr, "tumble: %s\n", printable(e.what()).c_str());
    return 1;
  }
  printSummary(scene, *world, steps, stepSeconds, start, totals(*world), reversals);
  warnings.print();
  if (snapshot) {
    try {
      snapshot->write(*world, *options.pngFile);
    } catch (const Error& e) {
      std::fprintf(stderr, "tumble: %s\n", printable(e.what()).c_str());
      return 1;
    }
    std::printf("  png                      %s (%dx%d)\n", printable(*options.pngFile).c_str(),
                kPngWidth, kPngHeight);
  }
  return 0;
}

}  // namespace tumble::demos
