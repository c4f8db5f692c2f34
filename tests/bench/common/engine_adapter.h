#pragma once
// One engine behind one interface: build a SceneSpec, step it by a fixed dt, read the states.

#include <memory>
#include <string>
#include <vector>

#include "bench_types.h"

namespace bench {

/// A named way of running an engine: the engine's own recommended settings ("default"), its
/// best-accuracy settings ("accurate"), or a point of a sweep ("substeps8", "iterations50", ...).
struct Preset {
  std::string name;         // short, no commas or spaces: it is a CSV field
  std::string description;  // the settings in words: solver, iterations, integrator, flags
};

class EngineAdapter {
public:
  virtual ~EngineAdapter() = default;
  /// "tumble", "bullet", "ode", "mujoco".
  virtual std::string engine() const = 0;
  /// The library's version as the library itself reports it (or its package's version).
  virtual std::string version() const = 0;
  /// The presets this engine runs `scene` with. Every engine offers "default" and "accurate".
  virtual std::vector<Preset> presets(const SceneSpec& scene) const = 0;
  /// What the engine lacks for this scene and how the adapter stands in (e.g. "no cone primitive:
  /// a 32-sided convex hull"), or "" when nothing is missing.
  virtual std::string substitutions(const SceneSpec& scene) const = 0;

  /// Builds the scene afresh (dropping any earlier one) to be advanced by steps of `dt` seconds.
  virtual void build(const SceneSpec& scene, const std::string& preset, double dt) = 0;
  /// Advances the built scene by one step of the dt given to build().
  virtual void step() = 0;
  /// The states of the scene's bodies, in SceneSpec::bodies order (static bodies included).
  virtual void readStates(std::vector<BodyState>& out) const = 0;

  // An engine that times the stages of its own step reports them here; the others keep these
  // defaults and leave the CSV's stage columns blank.
  /// The stages, in the order the step runs them: one CSV column each.
  virtual std::vector<std::string> stageNames() const { return {}; }
  /// Mean ms per step in each of stageNames() over the steps since build() or the last call.
  /// Each call starts the count afresh, so a call before the timed steps leaves untimed ones out.
  virtual std::vector<double> takeStageMilliseconds() { return {}; }
};

std::unique_ptr<EngineAdapter> makeTumbleAdapter();
// A peer in folder tests/bench/<peer> defines bench::make<Peer>Adapter() (makeBulletAdapter,
// makeOdeAdapter, ...); the build lists those it found in makeAdapters (adapters.cpp.in).

/// Every adapter this build has, Tumble first.
std::vector<std::unique_ptr<EngineAdapter>> makeAdapters();

}  // namespace bench
