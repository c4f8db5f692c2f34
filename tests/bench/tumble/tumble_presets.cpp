#include "tumble_presets.h"

#include <stdexcept>

namespace bench {
namespace {

struct TumblePreset {
  Preset preset;
  bool needsContacts;  // only worth running where there are contacts
  tumble::WorldSettings (*settings)();
};

// Scenes with this many bodies cost seconds per run: they get the sweep's main points only.
constexpr std::size_t kLargeScene = 100;
bool inLargeSceneSweep(const std::string& name) {
  return name == "default" || name == "accurate" || name == "threads2" || name == "substeps2" ||
         name == "substeps4" || name == "stiff" || name == "sequential_impulse" ||
         name == "symplectic4";
}

// The peers step on one thread, so every preset does too unless its name says otherwise.
tumble::WorldSettings defaults() {
  tumble::WorldSettings s;
  s.threads = 1;
  return s;
}

tumble::WorldSettings twoThreads() {
  tumble::WorldSettings s = defaults();
  s.threads = 2;
  return s;
}

tumble::WorldSettings accurate() {
  tumble::WorldSettings s = defaults();
  s.substeps = 16;
  s.contactHertz = 120.0;  // the cap at 16 substeps
  s.iterations = 2;
  s.relaxIterations = 2;
  s.angularIntegrator = tumble::AngularIntegrator::Symplectic4;
  return s;
}

// Stiffer contacts bought with substeps alone: a loaded contact settles W / (m omega^2) deep, and
// the frequency may rise with the substep rate (its cap is an eighth of it).
template <int N>
tumble::WorldSettings stiff() {
  tumble::WorldSettings s = defaults();
  s.substeps = N;
  s.contactHertz = 7.5 * N;  // the cap at N substeps of 1/60 s
  return s;
}

template <int N>
tumble::WorldSettings substeps() {
  tumble::WorldSettings s = defaults();
  s.substeps = N;
  return s;
}

tumble::WorldSettings iterations4() {
  tumble::WorldSettings s = defaults();
  s.iterations = 4;
  return s;
}

tumble::WorldSettings sleepingOn() {
  tumble::WorldSettings s = defaults();
  s.sleeping = true;
  return s;
}

tumble::WorldSettings sequentialImpulse() {
  tumble::WorldSettings s = defaults();
  s.contactSolver = tumble::ContactSolver::SequentialImpulse;
  s.substeps = 1;
  s.iterations = 10;
  return s;
}

template <tumble::AngularIntegrator I>
tumble::WorldSettings integrator() {
  tumble::WorldSettings s = defaults();
  s.angularIntegrator = I;
  return s;
}

const std::vector<TumblePreset>& table() {
  using tumble::AngularIntegrator;
  static const std::vector<TumblePreset> presets{
      {{"default",
        "WorldSettings{} on one thread: soft step, 8 substeps, 60 Hz, 1 iteration + 1 relax, symplectic2"},
       false,
       defaults},
      {{"threads2", "default on two threads (the same states, bit for bit)"}, true, twoThreads},
      {{"accurate", "soft step, 16 substeps, 120 Hz, 2 iterations + 2 relax, symplectic4"},
       false,
       accurate},
      {{"substeps1", "default with 1 substep (contacts capped at 7.5 Hz)"}, false, substeps<1>},
      {{"substeps2", "default with 2 substeps (contacts capped at 15 Hz)"}, false, substeps<2>},
      {{"substeps4", "default with 4 substeps (contacts capped at 30 Hz)"}, false, substeps<4>},
      {{"substeps16", "default with 16 substeps"}, false, substeps<16>},
      {{"stiff12", "default with 12 substeps and 90 Hz contacts"}, true, stiff<12>},
      {{"stiff", "default with 16 substeps and 120 Hz contacts"}, true, stiff<16>},
      {{"sleeping_on", "default with island sleeping on"}, false, sleepingOn},
      {{"iterations4", "default with 4 velocity iterations per substep"}, true, iterations4},
      {{"sequential_impulse", "sequential impulse, 1 substep, 10 iterations, Baumgarte 0.2"},
       true,
       sequentialImpulse},
      {{"tutorial", "default with the tutorial integrator (no gyroscopic term)"},
       false,
       integrator<AngularIntegrator::Tutorial>},
      {{"implicit_gyroscopic", "default with the implicit gyroscopic integrator"},
       false,
       integrator<AngularIntegrator::ImplicitGyroscopic>},
      {{"symplectic4", "default with the fourth-order symplectic integrator"},
       false,
       integrator<AngularIntegrator::Symplectic4>},
      {{"friction_on", "default with friction 0.5 on every body, which the scene does not need"},
       true,
       defaults},
  };
  return presets;
}

}  // namespace

std::vector<Preset> tumblePresets(const SceneSpec& scene) {
  std::vector<Preset> out;
  for (const TumblePreset& p : table()) {
    if (p.needsContacts && !scene.needs.contacts) continue;
    if (presetAddsFriction(p.preset.name) && scene.needs.friction) continue;
    if (scene.bodies.size() > kLargeScene && !inLargeSceneSweep(p.preset.name)) continue;
    out.push_back(p.preset);
  }
  return out;
}

tumble::WorldSettings tumbleSettings(const std::string& preset) {
  for (const TumblePreset& p : table())
    if (p.preset.name == preset) return p.settings();
  throw std::invalid_argument("tumble: no preset named '" + preset + "'");
}

bool presetAddsFriction(const std::string& preset) { return preset == "friction_on"; }

}  // namespace bench
