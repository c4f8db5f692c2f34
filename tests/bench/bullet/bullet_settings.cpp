#include "bullet_settings.h"

#include <algorithm>
#include <stdexcept>

namespace bench {
namespace {

// Dantzig's pivoting grows with the cube of the constraint rows (three per contact point), so the
// direct solver is offered only where a step stays within milliseconds.
constexpr int kMlcpMaxDynamicBodies = 8;

// What every preset shares; the per-preset part comes first in the description.
constexpr const char* kCommonSettings =
    "btDiscreteDynamicsWorld, btDbvtBroadphase, btDefaultCollisionConfiguration, "
    "one internal step of dt per step (stepSimulation(dt, 0)), deactivation disabled, "
    "gyroscopic term BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY (Bullet's default flag), "
    "warm starting 0.85, contact ERP2 0.2, split-impulse threshold -0.04 m, "
    "restitution only above 0.2 m/s closing speed, collision margin min(0.01 m, 5% of the "
    "smallest size) with boxes and cones shrunk so the margin-inflated shape has the spec's size, "
    "friction sqrt(mu_a mu_b) and restitution max(e_a, e_b) through Bullet's combine callbacks";

std::string describe(const BulletSettings& settings) {
  std::string text;
  if (settings.solver == BulletSolver::DantzigMlcp) {
    text = "btMLCPSolver with btDantzigSolver (direct LCP, sequential-impulse fallback of " +
           std::to_string(settings.iterations) +
           " iterations), minimum solver batch size 1 (one matrix per island)";
  } else {
    text = "btSequentialImpulseConstraintSolver, " + std::to_string(settings.iterations) +
           " iterations, minimum solver batch size 128";
  }
  text += settings.splitImpulse ? ", split impulse on" : ", split impulse off";
  text += ", one friction direction per contact point (along the sliding velocity)";
  if (settings.convexMultipointIterations > 0) {
    text += ", convex-convex multipoint iterations " +
            std::to_string(settings.convexMultipointIterations) +
            " (threshold 3 points; sphere pairs keep one point)";
  } else {
    text += ", one new convex-convex contact point per step (box-box pairs clip a full manifold)";
  }
  text += settings.continuousCollision
              ? ", swept-sphere CCD with predictive contacts on dynamic bodies (motion threshold "
                "half, sphere 0.9 of the inscribed radius)"
              : ", no CCD";
  return text + "; " + kCommonSettings;
}

int dynamicBodyCount(const SceneSpec& scene) {
  return static_cast<int>(std::count_if(scene.bodies.begin(), scene.bodies.end(),
                                        [](const BodySpec& body) { return body.mass > 0.0; }));
}

}  // namespace

std::vector<BulletPreset> bulletPresets(const SceneSpec& scene) {
  std::vector<BulletPreset> presets;

  const BulletSettings defaults;
  presets.push_back({{"default", describe(defaults)}, defaults});

  BulletSettings accurate;
  // Bullet's SOLVER_USE_2_FRICTION_DIRECTIONS is left off: it clamps each direction on its own,
  // and on the benchmark's sliding and stacking scenes it measured worse, not better.
  accurate.iterations = 50;
  accurate.convexMultipointIterations = 3;
  // Bullet's CCD adds predictive contacts that carry no restitution, so it is paid for only
  // where a fast body could pass through a thin one.
  accurate.continuousCollision = scene.needs.speculative;
  presets.push_back({{"accurate", describe(accurate)}, accurate});

  if (dynamicBodyCount(scene) <= kMlcpMaxDynamicBodies) {
    BulletSettings mlcp = accurate;
    mlcp.solver = BulletSolver::DantzigMlcp;
    mlcp.iterations = 10;
    presets.push_back({{"mlcp", describe(mlcp)}, mlcp});
  }
  return presets;
}

BulletSettings bulletSettings(const SceneSpec& scene, const std::string& presetName) {
  for (const BulletPreset& preset : bulletPresets(scene)) {
    if (preset.preset.name == presetName) return preset.settings;
  }
  throw std::invalid_argument("bullet: no preset '" + presetName + "' for scene '" + scene.name +
                              "'");
}

}  // namespace bench
