// bench_smoke's checks of what is particular to the MuJoCo adapter: the orientation of a
// principal spin, rebuilding afresh, growing MuJoCo's contact buffers, and the Newton presets'
// limit on free bodies.

#include <cmath>
#include <exception>
#include <string>

#include "smoke_check.h"

namespace bench {
namespace {

using Eigen::Vector3d;
using smoke::Checker;

void principalSpin(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // A spin about a principal axis of a tilted body stays as it is: the world angular velocity
  // must come back unchanged and the orientation must be the rotation w t applied to the start.
  BodySpec block = smoke::box(Vector3d(0.5, 0.25, 0.125), 1.0);
  block.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 1, 0).normalized()));
  const Vector3d axisWorld = block.orientation * Vector3d::UnitZ();
  const double rate = 2.0, t = 1.0;
  block.angularVelocity = rate * axisWorld;
  SceneSpec spec = smoke::scene("principal_spin", {block});
  spec.gravity = Vector3d::Zero();
  const BodyState s = smoke::simulate(adapter, spec, preset, t)[0];
  const Eigen::Quaterniond expected = Eigen::AngleAxisd(rate * t, axisWorld) * block.orientation;
  checker.check(preset, "principal spin 1 s: world w error [rad/s]",
                (s.angularVelocity - block.angularVelocity).norm(), 0.0, 1e-6);
  checker.check(preset, "principal spin 1 s: orientation error [rad]",
                s.orientation.angularDistance(expected), 0.0, 1e-6);
}

void rebuildIsFresh(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  BodySpec block = smoke::box(Vector3d::Constant(0.5), 1.0);
  block.position = Vector3d(0.0, 0.6, 0.0);
  block.angularVelocity = Vector3d(0.0, 1.0, 0.0);
  const SceneSpec spec = smoke::scene("rebuild", {smoke::ground(), block});
  const BodyState first = smoke::simulate(adapter, spec, preset, 1.0)[1];
  const BodyState second = smoke::simulate(adapter, spec, preset, 1.0)[1];
  checker.check(preset, "rebuild: same result twice",
                (first.position - second.position).norm() +
                    (first.angularVelocity - second.angularVelocity).norm(),
                0.0, 0.0);
}

void crowdedFloor(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // 64 boxes side by side, each pressed 0.1 mm into its neighbours (about what its weight sinks
  // it into the floor): MuJoCo finds up to 8 points per touching face, more contacts than the
  // adapter first makes room for, so the first step must grow MuJoCo's buffers and be redone.
  // The boxes only ease apart; none may sink, tilt or leave the floor.
  SceneSpec spec = smoke::scene("crowded_floor", {smoke::ground()});
  constexpr int kSide = 8;
  const double half = 0.25, spacing = 2.0 * half - 1e-4;
  for (int i = 0; i < kSide * kSide; ++i) {
    BodySpec block = smoke::box(Vector3d::Constant(half), 1.0);
    block.position = Vector3d(spacing * (i % kSide - 0.5 * (kSide - 1)), half,
                              spacing * (i / kSide - 0.5 * (kSide - 1)));
    spec.bodies.push_back(block);
  }
  const std::vector<BodyState> states = smoke::simulate(adapter, spec, preset, 0.5);
  double sink = 0.0, tilt = 0.0, spread = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    sink = std::max(sink, std::abs(states[i].position.y() - half));
    tilt = std::max(tilt, states[i].orientation.angularDistance(Eigen::Quaterniond::Identity()));
    spread = std::max(spread, (states[i].position - spec.bodies[i].position).norm());
  }
  checker.check(preset, "crowded floor 0.5 s: worst |y - h| [m]", sink, 0.0, 5e-3);
  checker.check(preset, "crowded floor 0.5 s: worst tilt [rad]", tilt, 0.0, 1e-3);
  checker.check(preset, "crowded floor 0.5 s: worst displacement [m]", spread, 0.0, 1e-3);
}

void newtonLimit(EngineAdapter& adapter, const std::string&, Checker& checker) {
  // Past 300 free bodies the Newton presets decline; CG builds the same scene.
  SceneSpec spec = smoke::scene("many_spheres", {});
  spec.gravity = Vector3d::Zero();
  for (int i = 0; i < 301; ++i) {
    BodySpec ball = smoke::sphere(0.1, 1.0);
    ball.position = Vector3d(0.5 * (i % 20), 0.5 * (i / 20), 0.0);
    spec.bodies.push_back(ball);
  }
  for (const std::string preset : {"default", "cg"}) {
    bool built = true;
    try {
      adapter.build(spec, preset, smoke::kDt);
      adapter.step();
    } catch (const std::exception&) {
      built = false;
    }
    checker.check(preset, "301 free bodies: builds (1) or declines (0)", built ? 1.0 : 0.0,
                  preset == "cg" ? 1.0 : 0.0, 0.0);
  }
}

}  // namespace

smoke::EngineChecks mujocoChecks() {
  return {1e-9,
          {{"mujoco_principal_spin", true, principalSpin},
           {"mujoco_rebuild", true, rebuildIsFresh},
           {"mujoco_crowded_floor", true, crowdedFloor},
           {"mujoco_newton_limit", false, newtonLimit}}};
}

}  // namespace bench
