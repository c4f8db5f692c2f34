// bench_smoke's checks of what is particular to the ODE adapter: its orientation convention,
// QuickStep on a stack, and the warnings ODE raised.

#include <cstdio>
#include <string>

#include "ode_messages.h"
#include "smoke_check.h"

namespace bench {
namespace {

using Eigen::Vector3d;
using smoke::Checker;

void orientationConvention(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // A body with equal principal moments turns at constant world angular velocity, so after t its
  // body-to-world orientation is the rotation by |w| t about w applied after the initial one; a
  // world-to-body reading would be the inverse.
  BodySpec ball = smoke::sphere(0.5, 1.0);
  ball.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Vector3d(1, 2, 3).normalized()));
  ball.angularVelocity = Vector3d(0.0, 0.0, 2.0);
  SceneSpec spec = smoke::scene("uniform_spin", {ball});
  spec.gravity = Vector3d::Zero();
  const BodyState s = smoke::simulate(adapter, spec, preset, 1.0)[0];
  const Eigen::Quaterniond expected =
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Vector3d::UnitZ())) * ball.orientation;
  checker.check(preset, "uniform spin 1 s: orientation error [rad]",
                s.orientation.angularDistance(expected), 0.0, 1e-3);
}

void tower(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  SceneSpec spec = smoke::scene("tower", {smoke::ground()});
  for (int i = 0; i < 5; ++i) {
    BodySpec cube = smoke::box(Vector3d::Constant(0.5), 1.0);
    cube.position = Vector3d(0.0, 0.5 + i, 0.0);
    spec.bodies.push_back(cube);
  }
  double worst = 0.0;
  smoke::simulate(adapter, spec, preset, 5.0, smoke::kDt,
                  [&](int, const std::vector<BodyState>& s) {
                    for (std::size_t i = 1; i < s.size(); ++i)
                      worst = std::max(worst, (s[i].position - spec.bodies[i].position).norm());
                  });
  // A few centimetres is QuickStep's iteration error; a solver that loses the stack moves cubes by
  // tens of centimetres.
  checker.check(preset, "tower of 5 cubes 5 s: max drift [m]", worst, 0.0, 0.05);
}

void warnings(EngineAdapter&, const std::string&, Checker& checker) {
  checker.note("all", "ODE warnings so far: " + std::to_string(ode::odeMessagesSoFar()));
}

}  // namespace

smoke::EngineChecks odeChecks() {
  return {1e-9,
          {{"ode_orientation", true, orientationConvention},
           {"ode_tower", true, tower},
           {"ode_warnings", false, warnings}}};
}

}  // namespace bench
