// The checks every adapter runs: small scenes whose answers are known exactly or nearly so.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "smoke_check.h"

namespace bench::smoke {
namespace {

using Eigen::Vector3d;

void freeFall(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  BodySpec ball = sphere(0.5, 1.0);
  ball.position = Vector3d(0.0, 10.0, 0.0);
  const BodyState s = simulate(adapter, scene("free_fall", {ball}), preset, 1.0)[0];
  // Semi-implicit Euler lands g t dt / 2 below the parabola after t; RK4 is exact.
  checker.check(preset, "free fall 1 s: y [m] vs 10 - g t^2/2", s.position.y(), 10.0 - 0.5 * kG,
                0.5 * kG * kDt + checker.roundOff());
  checker.check(preset, "free fall 1 s: vy [m/s] vs -g t", s.linearVelocity.y(), -kG,
                checker.roundOff());
}

// A body set down exactly touching the ground must stay where it is.
void resting(EngineAdapter& adapter, const std::string& preset, Checker& checker, BodySpec body,
             double height, double speedTolerance, const std::string& label) {
  body.position = Vector3d(0.0, height, 0.0);
  double drift = 0.0, sink = 0.0, sideways = 0.0, tilt = 0.0;
  const BodyState last = simulate(adapter, scene("resting", {ground(), body}), preset, 5.0, kDt,
                                  [&](int, const std::vector<BodyState>& s) {
                                    const Vector3d moved = s[1].position - body.position;
                                    drift = std::max(drift, moved.norm());
                                    sink = std::max(sink, std::abs(moved.y()));
                                    sideways = std::max(sideways, std::hypot(moved.x(), moved.z()));
                                    tilt = std::max(tilt, tiltDegrees(s[1].orientation));
                                  })[1];
  checker.check(preset, label + " 5 s: final height [m]", last.position.y(), height, 5e-3);
  checker.check(preset, label + " 5 s: max drift [m]", drift, 0.0, 5e-3);
  checker.check(preset, label + " 5 s: max |y drift| [m]", sink, 0.0, 5e-3);
  checker.check(preset, label + " 5 s: max horizontal drift [m]", sideways, 0.0, 5e-3);
  // Bullet's default finds one new point per step between a cone and a box, and MuJoCo's MPR
  // one per cone pair, so a cone rocks a little on its base.
  checker.check(preset, label + " 5 s: max tilt [deg]", tilt, 0.0, 0.5);
  checker.check(preset, label + " 5 s: final |v| [m/s]", last.linearVelocity.norm(), 0.0,
                speedTolerance);
}

void restingSphere(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // MuJoCo's soft contact leaves a resting body creeping at a few hundredths of a mm/s.
  resting(adapter, preset, checker, sphere(0.5, 1.0), 0.5, 1e-4, "sphere on box");
}
void restingBox(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  resting(adapter, preset, checker, box(Vector3d::Constant(0.5), 1.0), 0.5, 1e-4, "box on box");
}
void restingCone(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // Its centre of mass h/4 above the ground; the shape's own frame would report h/2.
  // A cone whose base meets the ground in a few points rocks on them at mm/s (ODE: 4 mm/s).
  resting(adapter, preset, checker, cone(0.5, 1.0, 1.0), 0.25, 0.01, "cone on its base");
}

void coneDrop(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // Dropped base down from rest, the centre of mass must settle h/4 above the ground, not h/2
  // (where the shape's centre would put it).
  BodySpec body = cone(0.5, 1.0, 1.0);
  body.position = Vector3d(0.0, 0.35, 0.0);
  const BodyState s = simulate(adapter, scene("cone_drop", {ground(), body}), preset, 2.0)[1];
  checker.check(preset, "dropped cone 2 s: centre of mass y [m] (h/4)", s.position.y(), 0.25, 5e-3);
}

double kineticEnergy(const BodySpec& body, const BodyState& s) {
  const Vector3d w = s.orientation.conjugate() * s.angularVelocity;
  return 0.5 * w.dot(body.principalInertia.cwiseProduct(w));
}

Vector3d angularMomentum(const BodySpec& body, const BodyState& s) {
  const Vector3d w = s.orientation.conjugate() * s.angularVelocity;
  return s.orientation * body.principalInertia.cwiseProduct(w);
}

struct SpinDrift {
  double energyLoss = 0.0, energyGain = 0.0, magnitude = 0.0, vector = 0.0, centre = 0.0;
};

// Torque free, energy and angular momentum are constants of the motion and the centre of mass
// stays put. Energy and |L| alone cannot tell a missing gyroscopic term: without it the body
// turns about a fixed world axis, which keeps both; the direction of L is what then goes wrong.
SpinDrift freeSpin(EngineAdapter& adapter, const std::string& preset, const BodySpec& body,
                   double seconds) {
  SceneSpec spec = scene("free_spin", {body});
  spec.gravity = Vector3d::Zero();
  spec.needs = {false, false, true, false};
  BodyState start;
  start.position = body.position;
  start.orientation = body.orientation;
  start.angularVelocity = body.angularVelocity;
  const double e0 = kineticEnergy(body, start);
  const Vector3d l0 = angularMomentum(body, start);
  SpinDrift drift;
  simulate(adapter, spec, preset, seconds, kDt, [&](int, const std::vector<BodyState>& s) {
    const double relative = kineticEnergy(body, s[0]) / e0 - 1.0;
    drift.energyLoss = std::max(drift.energyLoss, -relative);
    drift.energyGain = std::max(drift.energyGain, relative);
    const Vector3d l = angularMomentum(body, s[0]);
    drift.magnitude = std::max(drift.magnitude, std::abs(l.norm() / l0.norm() - 1.0));
    drift.vector = std::max(drift.vector, (l - l0).norm() / l0.norm());
    drift.centre = std::max(drift.centre, (s[0].position - body.position).norm());
  });
  return drift;
}

void spinMajorAxis(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // Three distinct moments, tilted, turning mostly about the largest axis with a wobble: a
  // stable precession.
  BodySpec body = box(Vector3d(0.5, 0.25, 0.125), 1.0);
  body.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()));
  body.angularVelocity = body.orientation * Vector3d(0.2, 0.3, 5.0);
  const SpinDrift drift = freeSpin(adapter, preset, body, 10.0);
  // MuJoCo's explicit Euler presets gain about 2 % of the energy in 10 s (MuJoCo's own
  // integrators; its implicit preset and RK4 do better).
  const double tolerance = checker.tolerance(0.01, {{"mujoco", 0.05}});
  checker.check(preset, "spin about the major axis 10 s: max |E/E0 - 1|",
                std::max(drift.energyLoss, drift.energyGain), 0.0, tolerance);
  checker.check(preset, "spin about the major axis 10 s: max ||L|/|L0|-1|", drift.magnitude, 0.0,
                tolerance);
  checker.check(preset, "spin about the major axis 10 s: max |L-L0|/|L0|", drift.vector, 0.0,
                tolerance);
  checker.check(preset, "spin about the major axis 10 s: centre moved [m]", drift.centre, 0.0,
                checker.roundOff());
}

void spinMiddleAxis(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // Sides 1 x 2 x 3 m, turning mostly about the unstable middle axis: the body flips, and an
  // integrator's error in energy and L shows at once.
  BodySpec body = box(Vector3d(0.5, 1.0, 1.5), 1.0);
  body.angularVelocity = Vector3d(0.01, 5.0, 0.01);
  const SpinDrift drift = freeSpin(adapter, preset, body, 20.0);
  char text[200];
  std::snprintf(text, sizeof text,
                "spin about the middle axis 20 s: max energy loss %.3g, max ||L|/|L0|-1| %.3g, "
                "max |L-L0|/|L0| %.3g",
                drift.energyLoss, drift.magnitude, drift.vector);
  checker.note(preset, text);
  // Bullet's implicit gyroscopic step is known to bleed energy, and the note shows how much; it
  // must never add any. MuJoCo's explicit Euler presets (default, cg) gain about 30 % over the
  // flips; the check still tells that from a blow-up.
  checker.check(preset, "spin about the middle axis 20 s: max energy gain", drift.energyGain, 0.0,
                checker.tolerance(0.05, {{"bullet", checker.roundOff()}, {"mujoco", 0.5}}));
}

void coneCentreOfMass(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // Tilted, tumbling and drifting without gravity: the centre of mass moves at its constant
  // velocity whatever the spin, while the shape's centre circles it at a quarter of the height.
  BodySpec body = cone(0.5, 1.0, 2.0);
  body.position = Vector3d(1.0, 2.0, 3.0);
  body.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1, 0, 1).normalized()));
  body.linearVelocity = Vector3d(1.0, 2.0, 0.0);
  body.angularVelocity = Vector3d(3.0, 0.0, -2.0);
  SceneSpec spec = scene("cone_com", {body});
  spec.gravity = Vector3d::Zero();
  adapter.build(spec, preset, kDt);
  std::vector<BodyState> states;
  adapter.readStates(states);
  checker.check(preset, "cone at t = 0: reported point - spec [m]",
                (states[0].position - body.position).norm(), 0.0, checker.roundOff());
  double wander = 0.0;
  simulate(adapter, spec, preset, 2.0, kDt, [&](int i, const std::vector<BodyState>& s) {
    const Vector3d expected = body.position + i * kDt * body.linearVelocity;
    wander = std::max(wander, (s[0].position - expected).norm());
  });
  checker.check(preset, "tumbling cone 2 s: max |centre - p0 - v t| [m]", wander, 0.0,
                checker.roundOff());
}

// A ball of radius 0.1 m dropped from 1 m: the highest point after the first bounce.
double bounceApex(EngineAdapter& adapter, const std::string& preset, double restitution,
                  double dt) {
  BodySpec ball = sphere(0.1, 1.0);
  ball.position = Vector3d(0.0, 1.1, 0.0);
  ball.restitution = restitution;
  bool rising = false, falling = false;
  double apex = 0.0;
  simulate(adapter, scene("bounce", {ground(), ball}), preset, 2.0, dt,
           [&](int, const std::vector<BodyState>& s) {
             if (falling) return;
             const double vy = s[1].linearVelocity.y();
             if (vy > 0.0) rising = true;
             if (rising) apex = std::max(apex, s[1].position.y() - 0.1);
             falling = rising && vy < 0.0;
           });
  return apex;
}

void bounce(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // Pair restitution max(0.5, 0) = 0.5: the first bounce rises to e^2 of the drop. At 1/60 s the
  // impact falls between steps, which moves the apex by up to a third; the tolerance still tells
  // the rule apart from the product (no bounce) and the mean (0.0625).
  checker.check(preset, "bounce e=0.5 at 1/60 s: first apex / drop",
                bounceApex(adapter, preset, 0.5, kDt), 0.25, 0.1);
  // At 1/240 s the impact is resolved finely enough to read the rebound speed off the apex.
  for (const double e : {0.5, 1.0}) {
    const double apex = bounceApex(adapter, preset, e, 1.0 / 240.0);
    char what[80];
    std::snprintf(what, sizeof what, "bounce e=%.1f at 1/240 s: rebound/impact speed", e);
    checker.check(preset, what, std::sqrt(std::max(0.0, apex)), e, 0.1);
  }
}

void slidingFriction(EngineAdapter& adapter, const std::string& preset, Checker& checker) {
  // A box sliding at 3 m/s on a floor of another material: pair friction sqrt(0.5 * 0.2), where
  // the product rule (Bullet's own) gives 0.1, the max (MuJoCo's) 0.5 and the min 0.2.
  BodySpec floor = ground();
  floor.friction = 0.2;
  BodySpec block = box(Vector3d::Constant(0.25), 1.0);
  block.friction = 0.5;
  block.position = Vector3d(0.0, 0.25, 0.0);
  block.linearVelocity = Vector3d(3.0, 0.0, 0.0);
  const BodyState s = simulate(adapter, scene("sliding", {floor, block}), preset, 3.0)[1];
  // Semi-implicit Euler loses mu g dt of speed per step and then moves at the new speed, which
  // sums to half a step's travel short of v^2 / (2 mu g).
  const double deceleration = std::sqrt(0.5 * 0.2) * kG;
  double expected = 0.0;
  for (double v = 3.0 - deceleration * kDt; v > 0.0; v -= deceleration * kDt) expected += v * kDt;
  // ODE's hard contact with a friction pyramid lands on the discrete answer; the soft contacts
  // of the others and the split impulses of Bullet do not.
  checker.check(preset, "slide 3 m/s, mu sqrt(.5*.2): distance [m]", s.position.x(), expected,
                checker.tolerance(0.05, {{"ode", 2e-3}}));
}

}  // namespace

const std::vector<NamedCheck>& commonChecks() {
  static const std::vector<NamedCheck> checks{
      {"free_fall", true, freeFall},
      {"resting_sphere", true, restingSphere},
      {"resting_box", true, restingBox},
      {"resting_cone", true, restingCone},
      {"cone_drop", true, coneDrop},
      {"spin_major_axis", true, spinMajorAxis},
      {"spin_middle_axis", true, spinMiddleAxis},
      {"cone_com", true, coneCentreOfMass},
      {"bounce_apex", true, bounce},
      {"slide_friction", true, slidingFriction},
  };
  return checks;
}

}  // namespace bench::smoke
