#pragma once
// The properties the fuzz tests hold every input to, shared by the seeded GoogleTest fuzzers
// (tests/module) and the libFuzzer targets (tests/fuzz). Each returns an empty string when the
// input was handled correctly and a description of what went wrong otherwise.

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "tumble/collision/narrow_phase.h"
#include "tumble/error.h"
#include "tumble/scene.h"

namespace tumble::testing {

/// A scene text must either parse (and then build a world that survives one step, or throw
/// tumble::Error) or throw tumble::Error. Any other exception is a bug; a crash is caught by the
/// sanitizers or the fuzzer.
inline std::string checkSceneText(std::string_view text) {
  Scene scene;
  try {
    scene = parseScene(text, "fuzz.json");
  } catch (const Error&) {
    return {};
  } catch (const std::exception& e) {
    return std::string("parseScene threw a non-tumble exception: ") + e.what();
  }
  try {
    std::unique_ptr<World> world = buildWorld(scene);
    // Stepping costs bodies x substeps x iterations; a mutated count can make one step take
    // minutes without being wrong, so only cheap scenes are stepped.
    const double cost = static_cast<double>(scene.bodies.size()) * scene.settings.substeps *
                        scene.settings.iterations;
    // Far-away positions and huge sizes, which crash FCL's tree or hang libccd, never get here:
    // the world refuses them (ModuleRobustness.*).
    if (cost <= 20000.0) world->step(scene.dt);
  } catch (const Error&) {
    return {};
  } catch (const std::exception& e) {
    return std::string("buildWorld or step threw a non-tumble exception: ") + e.what();
  }
  return {};
}

/// A narrowphase result must be either no contact or 1 to 4 points with finite positions,
/// anchors and depths and a unit normal. Valid shapes and poses must never throw.
inline std::string checkContact(const collision::Shape& a, const Pose& poseA,
                                const collision::Shape& b, const Pose& poseB, double margin) {
  std::optional<collision::Manifold> manifold;
  try {
    manifold = collision::collide(a, poseA, b, poseB, margin);
  } catch (const std::exception& e) {
    return std::string("collide threw on valid input: ") + e.what();
  }
  if (!manifold) return {};
  std::ostringstream problem;
  problem.precision(17);
  const collision::Manifold& m = *manifold;
  if (m.pointCount < 1 || m.pointCount > collision::kMaxManifoldPoints) {
    problem << "manifold with " << m.pointCount << " points";
  } else if (!m.normal.allFinite() || std::abs(m.normal.norm() - 1.0) > 1e-6) {
    problem << "normal (" << m.normal.transpose() << ") is not a unit vector";
  } else {
    for (const collision::ContactPoint& p : m.contacts()) {
      if (!p.position.allFinite() || !p.localA.allFinite() || !p.localB.allFinite()) {
        problem << "non-finite point (" << p.position.transpose() << ")";
        break;
      }
      if (!std::isfinite(p.depth)) {
        problem << "non-finite depth " << p.depth;
        break;
      }
    }
  }
  if (problem.tellp() == 0) return {};
  problem << " for " << collision::shapeName(a) << " at (" << poseA.position.transpose() << ") vs "
          << collision::shapeName(b) << " at (" << poseB.position.transpose() << "), margin "
          << margin;
  return problem.str();
}

}  // namespace tumble::testing
