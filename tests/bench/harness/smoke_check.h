#pragma once
// What bench_smoke's checks are made of: a checker that prints each result beside its analytic
// answer and counts those outside tolerance, the bodies the checks' small scenes are built from,
// and the tables of checks (those every adapter runs, and those of one adapter's conventions).

#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bench_types.h"
#include "engine_adapter.h"

namespace bench::smoke {

inline constexpr double kG = 9.81;
inline constexpr double kDt = 1.0 / 60.0;

class Checker {
public:
  /// `roundOff` is what an answer that should come out exactly may be off by in this engine.
  Checker(std::string engine, double roundOff);
  const std::string& engine() const { return engine_; }
  double roundOff() const { return roundOff_; }
  /// `fallback`, or the tolerance `overrides` names for this engine.
  double tolerance(double fallback,
                   std::initializer_list<std::pair<const char*, double>> overrides) const;

  /// Prints the result; out of tolerance (or not finite) it counts as a failure.
  void check(const std::string& preset, const std::string& what, double measured, double expected,
             double tolerance);
  /// Prints a figure that is shown, not checked.
  void note(const std::string& preset, const std::string& text) const;

  int checks() const { return checks_; }
  int failures() const { return failures_; }

private:
  std::string engine_;
  double roundOff_;
  int checks_ = 0, failures_ = 0;
};

/// One check: a small scene with a known answer, named so that --scenes can pick it.
struct NamedCheck {
  std::string name;
  /// Run once for each of the adapter's presets, or once with preset "".
  bool perPreset = true;
  std::function<void(EngineAdapter&, const std::string& preset, Checker&)> run;
};

/// What an adapter adds to the checks every adapter runs.
struct EngineChecks {
  double roundOff = 1e-9;
  /// Checks of this adapter's own conventions and limits.
  std::vector<NamedCheck> particular;
};

/// The checks every adapter runs.
const std::vector<NamedCheck>& commonChecks();

/// Each engine's EngineChecks by engine name; an engine missing from it takes the defaults.
/// Generated at configure time from the peers that are built (smoke_registry.cpp.in).
std::map<std::string, EngineChecks> engineChecks();

// The bodies of the checks' scenes, each with its solid's mass properties.
/// A static box 20 m wide whose top face is the plane y = `topY`.
BodySpec ground(double topY = 0.0);
BodySpec sphere(double radius, double mass);
BodySpec box(const Eigen::Vector3d& halfExtents, double mass);
/// A solid cone: its centre of mass (the body frame) lies h/4 above the base, so the shape,
/// centred at mid-height, is offset h/4 up.
BodySpec cone(double radius, double height, double mass);
SceneSpec scene(const std::string& name, std::vector<BodySpec> bodies);

int stepsFor(double seconds, double dt = kDt);
/// The angle between the body's y axis and the world's (deg).
double tiltDegrees(const Eigen::Quaterniond& orientation);
/// Builds `spec`, steps it for `seconds` and hands the states after each step to `watch`
/// (when given); returns the last states.
std::vector<BodyState> simulate(
    EngineAdapter& adapter, const SceneSpec& spec, const std::string& preset, double seconds,
    double dt = kDt,
    const std::function<void(int step, const std::vector<BodyState>&)>& watch = {});

}  // namespace bench::smoke
