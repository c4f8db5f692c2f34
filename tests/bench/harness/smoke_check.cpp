#include "smoke_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace bench::smoke {

Checker::Checker(std::string engine, double roundOff)
    : engine_(std::move(engine)), roundOff_(roundOff) {}

double Checker::tolerance(double fallback,
                          std::initializer_list<std::pair<const char*, double>> overrides) const {
  for (const auto& [engine, value] : overrides)
    if (engine_ == engine) return value;
  return fallback;
}

void Checker::check(const std::string& preset, const std::string& what, double measured,
                    double expected, double tolerance) {
  const bool ok = std::isfinite(measured) && std::abs(measured - expected) <= tolerance;
  ++checks_;
  if (!ok) ++failures_;
  std::printf("  %-9s %-46s %13.6g  expected %13.6g  +- %-9.3g %s\n", preset.c_str(), what.c_str(),
              measured, expected, tolerance, ok ? "ok" : "FAIL");
}

void Checker::note(const std::string& preset, const std::string& text) const {
  std::printf("  %-9s %s\n", preset.c_str(), text.c_str());
}

BodySpec ground(double topY) {
  BodySpec body = box(Eigen::Vector3d(10.0, 0.5, 10.0), 0.0);
  body.name = "ground";
  body.position = Eigen::Vector3d(0.0, topY - 0.5, 0.0);
  return body;
}

BodySpec sphere(double radius, double mass) {
  BodySpec body;
  body.name = "sphere";
  body.shape = ShapeKind::Sphere;
  body.radius = radius;
  body.mass = mass;
  body.principalInertia = Eigen::Vector3d::Constant(0.4 * mass * radius * radius);
  return body;
}

BodySpec box(const Eigen::Vector3d& halfExtents, double mass) {
  BodySpec body;
  body.name = "box";
  body.shape = ShapeKind::Box;
  body.halfExtents = halfExtents;
  body.mass = mass;
  const Eigen::Vector3d s = (2.0 * halfExtents).cwiseAbs2();
  body.principalInertia =
      mass / 12.0 * Eigen::Vector3d(s.y() + s.z(), s.x() + s.z(), s.x() + s.y());
  return body;
}

BodySpec cone(double radius, double height, double mass) {
  BodySpec body;
  body.name = "cone";
  body.shape = ShapeKind::Cone;
  body.radius = radius;
  body.height = height;
  body.shapeOffset = Eigen::Vector3d(0.0, 0.25 * height, 0.0);
  body.mass = mass;
  const double transverse = mass * (0.15 * radius * radius + 0.0375 * height * height);
  body.principalInertia = Eigen::Vector3d(transverse, 0.3 * mass * radius * radius, transverse);
  return body;
}

SceneSpec scene(const std::string& name, std::vector<BodySpec> bodies) {
  SceneSpec spec;
  spec.name = name;
  spec.bodies = std::move(bodies);
  return spec;
}

int stepsFor(double seconds, double dt) { return static_cast<int>(std::lround(seconds / dt)); }

double tiltDegrees(const Eigen::Quaterniond& orientation) {
  const double cosine = (orientation * Eigen::Vector3d::UnitY()).y();
  return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

std::vector<BodyState> simulate(
    EngineAdapter& adapter, const SceneSpec& spec, const std::string& preset, double seconds,
    double dt, const std::function<void(int step, const std::vector<BodyState>&)>& watch) {
  adapter.build(spec, preset, dt);
  std::vector<BodyState> states;
  const int steps = stepsFor(seconds, dt);
  for (int i = 1; i <= steps; ++i) {
    adapter.step();
    if (watch || i == steps) adapter.readStates(states);
    if (watch) watch(i, states);
  }
  if (steps == 0) adapter.readStates(states);
  return states;
}

}  // namespace bench::smoke
