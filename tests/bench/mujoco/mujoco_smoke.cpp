// Runs small scenes through the MuJoCo adapter and prints each result beside its analytic answer.
// Soft contacts and discrete integration make every answer approximate, so each line prints the
// numbers and a tolerance; the exit status counts the lines out of tolerance.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "engine_adapter.h"

namespace {

using bench::BodySpec;
using bench::BodyState;
using bench::SceneSpec;
using bench::ShapeKind;

constexpr double kG = 9.81;

int g_failures = 0;

void report(const std::string& preset, const char* what, double measured, double expected,
            double tolerance) {
  const double error = std::abs(measured - expected);
  const bool ok = error <= tolerance;
  if (!ok) ++g_failures;
  std::printf("%-9s %-44s measured %+.6e  expected %+.6e  |err| %.2e  tol %.1e  %s\n",
              preset.c_str(), what, measured, expected, error, tolerance, ok ? "ok" : "FAIL");
}

std::vector<BodyState> simulate(bench::EngineAdapter& adapter, const SceneSpec& scene,
                                const std::string& preset, double dt, double seconds) {
  adapter.build(scene, preset, dt);
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) adapter.step();
  std::vector<BodyState> states;
  adapter.readStates(states);
  return states;
}

BodySpec box(Eigen::Vector3d halfExtents, double mass) {
  BodySpec body;
  body.shape = ShapeKind::Box;
  body.halfExtents = halfExtents;
  body.mass = mass;
  const Eigen::Vector3d e = 2.0 * halfExtents;
  body.principalInertia =
      mass / 12.0 *
      Eigen::Vector3d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(),
                      e.x() * e.x() + e.y() * e.y());
  return body;
}

BodySpec ground(double topY = 0.0) {
  BodySpec body = box({10.0, 0.5, 10.0}, 0.0);
  body.name = "ground";
  body.position = {0.0, topY - 0.5, 0.0};
  return body;
}

BodySpec sphere(double radius, double mass) {
  BodySpec body;
  body.shape = ShapeKind::Sphere;
  body.radius = radius;
  body.mass = mass;
  body.principalInertia = Eigen::Vector3d::Constant(0.4 * mass * radius * radius);
  return body;
}

/// A solid cone's centre of mass lies h/4 above its base, so its shape (centred at mid-height)
/// sits h/4 above the body frame.
BodySpec cone(double radius, double height, double mass) {
  BodySpec body;
  body.shape = ShapeKind::Cone;
  body.radius = radius;
  body.height = height;
  body.mass = mass;
  body.shapeOffset = {0.0, 0.25 * height, 0.0};
  const double across = mass * (3.0 / 20.0 * radius * radius + 3.0 / 80.0 * height * height);
  body.principalInertia = {across, 0.3 * mass * radius * radius, across};
  return body;
}

void freeFall(bench::EngineAdapter& adapter, const std::string& preset) {
  SceneSpec scene;
  scene.name = "free_fall";
  BodySpec ball = sphere(0.5, 1.0);
  ball.position = {0.0, 10.0, 0.0};
  scene.bodies = {ball};
  const double dt = 1.0 / 60.0, t = 1.0;
  const BodyState s = simulate(adapter, scene, preset, dt, t)[0];
  // Semi-implicit Euler lands g t dt / 2 low; RK4 is exact for constant acceleration.
  report(preset, "free fall: y after 1 s", s.position.y(), 10.0 - 0.5 * kG * t * t,
         0.5 * kG * t * dt + 1e-9);
  report(preset, "free fall: vy after 1 s", s.linearVelocity.y(), -kG * t, 1e-9);
}

void restingBox(bench::EngineAdapter& adapter, const std::string& preset) {
  SceneSpec scene;
  scene.name = "resting_box";
  BodySpec block = box({0.5, 0.5, 0.5}, 1.0);
  block.position = {0.0, 0.5, 0.0};
  scene.bodies = {ground(), block};
  const BodyState s = simulate(adapter, scene, preset, 1.0 / 60.0, 5.0)[1];
  // Soft contact: MuJoCo lets a resting box sink by about a millimetre.
  report(preset, "resting box: y after 5 s (sink)", s.position.y(), 0.5, 5e-3);
  report(preset, "resting box: horizontal drift", std::hypot(s.position.x(), s.position.z()), 0.0,
         1e-6);
  report(preset, "resting box: tilt (rad)", s.orientation.angularDistance(block.orientation), 0.0,
         1e-6);
  report(preset, "resting box: |v| after 5 s", s.linearVelocity.norm(), 0.0, 1e-4);
}

double kineticEnergy(const BodySpec& body, const BodyState& s) {
  const Eigen::Vector3d w = s.orientation.conjugate() * s.angularVelocity;
  return 0.5 * w.dot(body.principalInertia.cwiseProduct(w));
}

Eigen::Vector3d angularMomentum(const BodySpec& body, const BodyState& s) {
  const Eigen::Vector3d w = s.orientation.conjugate() * s.angularVelocity;
  return s.orientation * body.principalInertia.cwiseProduct(w);
}

void spinningBox(bench::EngineAdapter& adapter, const std::string& preset) {
  SceneSpec scene;
  scene.name = "torque_free_spin";
  scene.gravity.setZero();
  scene.needs = {false, false, true, false};
  BodySpec block = box({0.5, 0.25, 0.125}, 1.0);  // principal moments all different
  block.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  // Mostly about the major axis, with a wobble.
  block.angularVelocity = block.orientation * Eigen::Vector3d(0.2, 0.3, 5.0);
  scene.bodies = {block};
  BodyState start;
  start.orientation = block.orientation;
  start.angularVelocity = block.angularVelocity;
  const BodyState s = simulate(adapter, scene, preset, 1.0 / 60.0, 10.0)[0];
  const double e0 = kineticEnergy(block, start);
  const double l0 = angularMomentum(block, start).norm();
  report(preset, "spin: energy relative change after 10 s", kineticEnergy(block, s) / e0 - 1.0, 0.0,
         0.05);
  report(preset, "spin: |L| relative change after 10 s",
         angularMomentum(block, s).norm() / l0 - 1.0, 0.0, 0.05);
  report(preset, "spin: direction of L (rad)",
         std::acos(std::min(1.0, angularMomentum(block, s).normalized().dot(
                                     angularMomentum(block, start).normalized()))),
         0.0, 0.05);
  report(preset, "spin: centre of mass moved", s.position.norm(), 0.0, 1e-12);
}

void principalSpin(bench::EngineAdapter& adapter, const std::string& preset) {
  // A spin about a principal axis of a tilted body stays as it is: the world angular velocity
  // must come back unchanged and the orientation must be the rotation w t applied to the start.
  SceneSpec scene;
  scene.name = "principal_spin";
  scene.gravity.setZero();
  BodySpec block = box({0.5, 0.25, 0.125}, 1.0);
  block.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Vector3d axisWorld = block.orientation * Eigen::Vector3d::UnitZ();
  const double rate = 2.0, t = 1.0;
  block.angularVelocity = rate * axisWorld;
  scene.bodies = {block};
  const BodyState s = simulate(adapter, scene, preset, 1.0 / 60.0, t)[0];
  const Eigen::Quaterniond expected = Eigen::AngleAxisd(rate * t, axisWorld) * block.orientation;
  report(preset, "principal spin: world w error",
         (s.angularVelocity - block.angularVelocity).norm(), 0.0, 1e-6);
  report(preset, "principal spin: orientation error (rad)", s.orientation.angularDistance(expected),
         0.0, 1e-6);
}

void restingCone(bench::EngineAdapter& adapter, const std::string& preset) {
  SceneSpec scene;
  scene.name = "resting_cone";
  BodySpec body = cone(0.5, 1.0, 1.0);
  body.position = {0.0, 0.25, 0.0};  // base on the ground, centre of mass h/4 above it
  scene.bodies = {ground(), body};
  const BodyState s = simulate(adapter, scene, preset, 1.0 / 60.0, 5.0)[1];
  const Eigen::Vector3d axis = s.orientation * Eigen::Vector3d::UnitY();
  report(preset, "resting cone: tilt after 5 s (rad)", std::acos(std::min(1.0, axis.y())), 0.0,
         1e-3);
  report(preset, "resting cone: centre of mass y (h/4)", s.position.y(), 0.25, 5e-3);
  report(preset, "resting cone: horizontal drift", std::hypot(s.position.x(), s.position.z()), 0.0,
         1e-3);
}

void coneCentreOfMass(bench::EngineAdapter& adapter, const std::string& preset) {
  // Spinning about a horizontal axis through its centre of mass, a free cone keeps that point
  // still; were the shape centre reported, it would circle at h/4.
  SceneSpec scene;
  scene.name = "cone_centre_of_mass";
  scene.gravity.setZero();
  BodySpec body = cone(0.5, 1.0, 1.0);
  body.position = {1.0, 2.0, 3.0};
  body.angularVelocity = {3.0, 0.0, 0.0};
  scene.bodies = {body};
  adapter.build(scene, preset, 1.0 / 60.0);
  std::vector<BodyState> states;
  adapter.readStates(states);
  report(preset, "cone: reported position at t=0 - spec",
         (states[0].position - body.position).norm(), 0.0, 0.0);
  const BodyState s = simulate(adapter, scene, preset, 1.0 / 60.0, 0.5)[0];
  report(preset, "cone: centre of mass moved while spinning", (s.position - body.position).norm(),
         0.0, 1e-12);
  // Drop it base down from rest: the centre of mass must settle h/4 above the ground, as in the
  // resting test, and not h/2 (where the shape centre would put it).
  SceneSpec drop;
  drop.name = "cone_drop";
  BodySpec dropped = cone(0.5, 1.0, 1.0);
  dropped.position = {0.0, 0.35, 0.0};
  drop.bodies = {ground(), dropped};
  const BodyState landed = simulate(adapter, drop, preset, 1.0 / 60.0, 2.0)[1];
  report(preset, "cone: dropped, centre of mass y (h/4)", landed.position.y(), 0.25, 5e-3);
}

void bounce(bench::EngineAdapter& adapter, const std::string& preset, double restitution) {
  // Rebound speed over impact speed, from the highest point after the first bounce.
  SceneSpec scene;
  scene.name = "bounce";
  BodySpec floor = ground();
  BodySpec ball = sphere(0.1, 1.0);
  const double dropHeight = 1.0;
  ball.position = {0.0, 0.1 + dropHeight, 0.0};
  ball.restitution = restitution;
  scene.bodies = {floor, ball};
  const double dt = 1.0 / 240.0;
  adapter.build(scene, preset, dt);
  std::vector<BodyState> states;
  double apex = 0.0;
  bool rising = false;
  for (int i = 0; i < static_cast<int>(2.0 / dt); ++i) {
    adapter.step();
    adapter.readStates(states);
    const BodyState& s = states[1];
    if (s.linearVelocity.y() > 0.0) rising = true;
    if (rising) apex = std::max(apex, s.position.y() - 0.1);
    if (rising && s.linearVelocity.y() < 0.0) break;
  }
  const std::string what =
      "bounce e=" + std::to_string(restitution).substr(0, 4) + ": rebound/impact speed";
  report(preset, what.c_str(), std::sqrt(std::max(0.0, apex) / dropHeight), restitution, 0.1);
}

void slidingFriction(bench::EngineAdapter& adapter, const std::string& preset) {
  // A box sliding at v0 on a floor of another material stops after v0^2 / (2 mu g) with
  // mu = sqrt(mu_box mu_floor): 0.316 here, where MuJoCo's own max rule would give 0.5.
  SceneSpec scene;
  scene.name = "sliding_friction";
  BodySpec floor = ground();
  floor.friction = 0.2;
  BodySpec block = box({0.25, 0.25, 0.25}, 1.0);
  block.friction = 0.5;
  block.position = {0.0, 0.25, 0.0};
  const double v0 = 3.0;
  block.linearVelocity = {v0, 0.0, 0.0};
  scene.bodies = {floor, block};
  const BodyState s = simulate(adapter, scene, preset, 1.0 / 60.0, 3.0)[1];
  const double mu = std::sqrt(0.5 * 0.2);
  report(preset, "sliding box: stopping distance (mu 0.5 on 0.2)", s.position.x(),
         v0 * v0 / (2.0 * mu * kG), 0.05);
}

void rebuildIsFresh(bench::EngineAdapter& adapter, const std::string& preset) {
  SceneSpec scene;
  scene.name = "rebuild";
  BodySpec block = box({0.5, 0.5, 0.5}, 1.0);
  block.position = {0.0, 0.6, 0.0};
  block.angularVelocity = {0.0, 1.0, 0.0};
  scene.bodies = {ground(), block};
  const BodyState first = simulate(adapter, scene, preset, 1.0 / 60.0, 1.0)[1];
  const BodyState second = simulate(adapter, scene, preset, 1.0 / 60.0, 1.0)[1];
  report(preset, "rebuild: same result twice",
         (first.position - second.position).norm() +
             (first.angularVelocity - second.angularVelocity).norm(),
         0.0, 0.0);
}

void crowdedFloor(bench::EngineAdapter& adapter, const std::string& preset) {
  // 64 boxes side by side, each pressed 0.1 mm into its neighbours (about what its weight sinks
  // it into the floor): MuJoCo finds up to 8 points per touching face, more contacts than the
  // adapter first makes room for, so the first step must grow MuJoCo's buffers and be redone.
  // The boxes only ease apart; none may sink, tilt or leave the floor.
  SceneSpec scene;
  scene.name = "crowded_floor";
  scene.bodies = {ground()};
  constexpr int kSide = 8;
  const double half = 0.25, spacing = 2.0 * half - 1e-4;
  for (int i = 0; i < kSide * kSide; ++i) {
    BodySpec block = box(Eigen::Vector3d::Constant(half), 1.0);
    block.position = {spacing * (i % kSide - 0.5 * (kSide - 1)), half,
                      spacing * (i / kSide - 0.5 * (kSide - 1))};
    scene.bodies.push_back(block);
  }
  const std::vector<BodyState> states = simulate(adapter, scene, preset, 1.0 / 60.0, 0.5);
  double sink = 0.0, tilt = 0.0, spread = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    sink = std::max(sink, std::abs(states[i].position.y() - half));
    tilt = std::max(tilt, states[i].orientation.angularDistance(Eigen::Quaterniond::Identity()));
    spread = std::max(spread, (states[i].position - scene.bodies[i].position).norm());
  }
  report(preset, "crowded floor: worst |y - h| after 0.5 s", sink, 0.0, 5e-3);
  report(preset, "crowded floor: worst tilt (rad)", tilt, 0.0, 1e-3);
  report(preset, "crowded floor: worst displacement", spread, 0.0, 1e-3);
}

void newtonLimit(bench::EngineAdapter& adapter) {
  // Past 300 free bodies the Newton presets decline; CG builds the same scene.
  SceneSpec scene;
  scene.name = "many_spheres";
  scene.gravity.setZero();
  for (int i = 0; i < 301; ++i) {
    BodySpec ball = sphere(0.1, 1.0);
    ball.position = {0.5 * (i % 20), 0.5 * (i / 20), 0.0};
    scene.bodies.push_back(ball);
  }
  for (const char* preset : {"default", "cg"}) {
    bool built = true;
    try {
      adapter.build(scene, preset, 1.0 / 60.0);
      adapter.step();
    } catch (const std::exception&) {
      built = false;
    }
    report(preset, "301 free bodies: builds (1) or declines (0)", built ? 1.0 : 0.0,
           std::string(preset) == "cg" ? 1.0 : 0.0, 0.0);
  }
}

}  // namespace

int main() {
  const std::unique_ptr<bench::EngineAdapter> adapter = bench::makeMujocoAdapter();
  std::printf("%s %s\n", adapter->engine().c_str(), adapter->version().c_str());
  SceneSpec probe;
  for (const bench::Preset& preset : adapter->presets(probe)) {
    std::printf("preset %s: %s\n", preset.name.c_str(), preset.description.c_str());
  }
  SceneSpec coneScene;
  coneScene.bodies = {ground(), cone(0.5, 1.0, 1.0)};
  coneScene.bodies[1].restitution = 0.5;
  coneScene.bodies[1].friction = 0.3;
  std::printf("substitutions (cone, e=0.5, mu 0.3 on 0.5): %s\n",
              adapter->substitutions(coneScene).c_str());

  for (const bench::Preset& preset : adapter->presets(probe)) {
    freeFall(*adapter, preset.name);
    restingBox(*adapter, preset.name);
    spinningBox(*adapter, preset.name);
    principalSpin(*adapter, preset.name);
    restingCone(*adapter, preset.name);
    coneCentreOfMass(*adapter, preset.name);
    bounce(*adapter, preset.name, 0.5);
    bounce(*adapter, preset.name, 1.0);
    slidingFriction(*adapter, preset.name);
    rebuildIsFresh(*adapter, preset.name);
    crowdedFloor(*adapter, preset.name);
  }
  newtonLimit(*adapter);
  std::printf("%d check(s) out of tolerance\n", g_failures);
  return g_failures == 0 ? 0 : 1;
}
