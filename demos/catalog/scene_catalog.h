#pragma once
// The scene catalogue: every scene Tumble ships, each one entry, which the CLI (`tumble list`,
// `tumble run`, `tumble export-scenes`), the viewer's picker, the scene tests and the benchmark
// all enumerate. demos/scenes/*.json is the catalogue written out (docs/scenes.md#catalogue).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "meter.h"
#include "scene_spec.h"
#include "tumble/scene.h"

namespace tumble::catalog {

/// A fresh meter for one run of `duration` seconds at time step `dt` (some references are sampled
/// at dt; some figures are read over the run's last part). `spec` is the scene the run builds.
using MeterFactory =
    std::function<std::unique_ptr<Meter>(const SceneSpec& spec, double dt, double duration)>;

struct SceneEntry {
  std::string name;         ///< what `tumble run NAME` takes; the JSON file's stem
  std::string description;  ///< one line for listings
  /// The scene as Tumble reads it: settings, dt, duration (the full run) and bodies.
  std::function<Scene()> build;
  double quickDuration = 1.0;  ///< s, for a smoke run: the scene tests, `tumble_bench --quick`
  SceneNeeds needs;            ///< what its physics needs, for the benchmark's presets

  // The meter: what is measured and its known answer. Scenes without one are for looking at.
  MeterFactory makeMeter;  ///< empty for a scene without a known answer
  std::string answer;      ///< the known answer the error is measured against, in words
  /// The largest error Tumble's default settings may show over the quick duration at the scene's
  /// own dt, with the reason for it in the entry; the scene tests hold Tumble to it.
  double tolerance = 0.0;
  /// The largest error any engine's default and accurate settings may show over the quick
  /// duration at the scene's dt (`bench_smoke`): loose enough for an engine that is right in its
  /// own way (softer contacts, another impulse order), tight enough to catch a wrong rule or a
  /// stack that falls.
  double peerTolerance = 0.0;
};

/// Every entry, in the order listings show them. Names are unique.
const std::vector<SceneEntry>& scenes();

/// The entry named `name`, or nullptr.
const SceneEntry* findScene(const std::string& name);

/// The engine-neutral description of a Tumble scene, for peer engines: mass properties as Tumble
/// derives them from each body's shape and mass or density. Throws tumble::Error for what a peer
/// cannot be given: world settings other than gravity and the defaults, damping, kinematic bodies.
SceneSpec toSpec(const Scene& scene, const SceneNeeds& needs = {});

/// Whether toSpec accepts the scene; when not, `why` says what stands in the way.
bool engineNeutral(const Scene& scene, std::string* why = nullptr);

/// `count` spheres dropped into an open box sized so that the pile is about as deep whatever the
/// count: the benchmark's scaling scene (spherepile is its 1,000).
Scene spherePile(int count);
/// The same box and count with the spheres stacked 5 mm apart, so that contacts start at once:
/// the scaling study times a full pile without simulating its fall.
Scene restingSpherePile(int count);

/// Writes every entry to DIR/NAME.json with tumble::saveScene; returns the files written.
std::vector<std::string> exportScenes(const std::string& directory);

}  // namespace tumble::catalog
