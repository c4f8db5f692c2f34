// Single contacts with closed-form answers: Coulomb friction on a slope and on the flat,
// restitution heights, and elastic impacts that must keep momentum and energy.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "meter_tools.h"
#include "scene_builders.h"
#include "scene_families.h"

namespace tumble::catalog {
namespace {

constexpr double kMu = 0.5;
constexpr SceneNeeds kFrictionless{
    .contacts = true, .friction = false, .gyroscopic = false, .speculative = false};
constexpr double kStickAngle = 26.0 * std::numbers::pi / 180.0;  // below atan(0.5) = 26.57 deg
constexpr double kSlideAngle = 27.5 * std::numbers::pi / 180.0;  // above it

Quat tiltAboutZ(double angle) { return Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ())); }

// A slab tilted by `angle` with its top face through `origin`, and a unit cube resting on it.
void addSlope(Scene& scene, const std::string& label, double angle, const Vec3& origin) {
  const Quat tilt = tiltAboutZ(angle);
  BodyDef slab =
      staticBox("slab-" + label, Vec3(10.0, 0.5, 2.0), origin - tilt * Vec3(0.0, 0.5, 0.0));
  slab.orientation = tilt;
  slab.friction = kMu;
  BodyDef block =
      solidBox("cube-" + label, Vec3::Constant(0.5), 1.0, origin + tilt * Vec3(0.0, 0.5, 0.0));
  block.orientation = tilt;
  block.friction = kMu;
  scene.bodies.push_back(slab);
  scene.bodies.push_back(block);
}

// Bodies 1 and 3: the cube below the friction angle must stay put, the one above must slide
// 1/2 g (sin a - mu cos a) t^2.
class SlopeMeter : public Meter {
public:
  void observe(double time, const std::vector<BodyState>& states) override {
    if (!started_) {
      stick0_ = states[1].position;
      slide0_ = states[3].position;
      started_ = true;
    }
    stick_ = std::max(stick_, (states[1].position - stick0_).norm());
    const Vec3 downhill = tiltAboutZ(kSlideAngle) * Vec3(-1.0, 0.0, 0.0);
    slid_ = (states[3].position - slide0_).dot(downhill);
    time_ = time;
  }
  Measurement result() const override {
    const double a = kG * (std::sin(kSlideAngle) - kMu * std::cos(kSlideAngle));
    const double exact = 0.5 * a * time_ * time_;
    const double slideError = std::abs(slid_ - exact);
    return {"distance_error",
            "m",
            std::max(stick_, slideError),
            {{"sticking_displacement_m", stick_},
             {"sliding_distance_m", slid_},
             {"sliding_exact_m", exact},
             {"sliding_error_m", slideError}}};
  }

private:
  bool started_ = false;
  Vec3 stick0_ = Vec3::Zero(), slide0_ = Vec3::Zero();
  double stick_ = 0.0, slid_ = 0.0, time_ = 0.0;
};

// Spheres meeting head on along the line of their centres get the closed-form impulse from the
// solver in one go: what is left is rounding, far below a micrometre per second.
constexpr double kExactImpactTolerance = 1e-6;  // m/s

// v0 = 5 m/s with mu = 0.5 stops after v0^2 / (2 mu g) = 2.548 m, at t = v0 / (mu g) = 1.019 s.
constexpr double kSlideSpeed = 5.0;

class SlidingMeter : public Meter {
public:
  void observe(double time, const std::vector<BodyState>& states) override {
    if (!started_) {
      x0_ = states[1].position.x();
      started_ = true;
    }
    x_ = states[1].position.x() - x0_;
    if (stopTime_ < 0.0 && states[1].linearVelocity.x() < 1e-3) stopTime_ = time;
    speed_ = states[1].linearVelocity.norm();
  }
  Measurement result() const override {
    const double distance = kSlideSpeed * kSlideSpeed / (2.0 * kMu * kG);
    const double stop = kSlideSpeed / (kMu * kG);
    return {"distance_error",
            "m",
            std::abs(x_ - distance),
            {{"distance_m", x_},
             {"exact_distance_m", distance},
             {"stop_time_s", stopTime_},
             {"stop_time_error_s", stopTime_ < 0.0 ? stop : std::abs(stopTime_ - stop)},
             {"final_speed_m_per_s", speed_}}};
  }

private:
  bool started_ = false;
  double x0_ = 0.0, x_ = 0.0, stopTime_ = -1.0, speed_ = 0.0;
};

// Balls dropped from 1 m (their lowest point) rebound to e^2, e^4, ... of it.
constexpr double kDropHeight = 1.0;
constexpr double kBallRadius = 0.25;
constexpr std::array<double, 2> kRestitutions{0.5, 0.8};
constexpr int kRebounds = 2;

class BounceMeter : public Meter {
public:
  void observe(double, const std::vector<BodyState>& states) override {
    for (std::size_t b = 0; b < kRestitutions.size(); ++b) {
      const BodyState& s = states[1 + b];
      const double vy = s.linearVelocity.y();
      // An apex is where the vertical velocity turns from up to down; the height of the ball's
      // energy at the last rising sample does not depend on where the sample fell.
      if (rising_[b] && vy <= 0.0 && apexes_[b].size() < kRebounds)
        apexes_[b].push_back(lastHeight_[b]);
      rising_[b] = vy > 0.0;
      lastHeight_[b] = s.position.y() - kBallRadius + vy * vy / (2.0 * kG);
    }
  }
  Measurement result() const override {
    Measurement m{"height_error", "m", 0.0, {}};
    for (std::size_t b = 0; b < kRestitutions.size(); ++b) {
      const double e = kRestitutions[b];
      double expected = kDropHeight;
      for (int k = 0; k < kRebounds; ++k) {
        expected *= e * e;
        // A rebound that never happened is as wrong as its whole height.
        const double got = k < static_cast<int>(apexes_[b].size()) ? apexes_[b][k] : 0.0;
        m.error = std::max(m.error, std::abs(got - expected));
        m.figures.push_back({"e" + std::to_string(static_cast<int>(std::lround(e * 10))) +
                                 "_rebound" + std::to_string(k + 1) + "_m",
                             got});
      }
    }
    return m;
  }

private:
  std::array<bool, 2> rising_{false, false};
  std::array<double, 2> lastHeight_{0.0, 0.0};
  std::array<std::vector<double>, 2> apexes_;
};

// Velocities after the impacts against the closed form, plus momentum and energy kept.
class ImpactMeter : public Meter {
public:
  ImpactMeter(std::vector<BodySpec> bodies, std::vector<double> expectedX)
      : bodies_(std::move(bodies)), expected_(std::move(expectedX)) {}
  void observe(double, const std::vector<BodyState>& states) override {
    if (!started_) {
      p0_ = linearMomentum(bodies_, states);
      e0_ = kineticEnergy(bodies_, states);
      started_ = true;
    }
    momentum_ = std::max(momentum_, (linearMomentum(bodies_, states) - p0_).norm());
    energy_ = std::max(energy_, std::abs(kineticEnergy(bodies_, states) - e0_) / e0_);
    last_ = states;
  }
  Measurement result() const override {
    double worst = 0.0;
    for (std::size_t i = 0; i < expected_.size(); ++i)
      worst = std::max(worst, (last_[i].linearVelocity - Vec3(expected_[i], 0, 0)).norm());
    Measurement m{"velocity_error",
                  "m/s",
                  worst,
                  {{"max_momentum_error_kg_m_per_s", momentum_},
                   {"max_energy_error_rel", energy_}}};
    for (std::size_t i = 0; i < last_.size(); ++i)
      m.figures.push_back(
          {"v" + std::to_string(i + 1) + "_x_m_per_s", last_[i].linearVelocity.x()});
    return m;
  }

private:
  std::vector<BodySpec> bodies_;
  std::vector<double> expected_;
  std::vector<BodyState> last_;
  bool started_ = false;
  Vec3 p0_ = Vec3::Zero();
  double e0_ = 1.0, momentum_ = 0.0, energy_ = 0.0;
};

BodyDef elasticBall(const std::string& name, double mass, double x, double vx) {
  BodyDef ball = solidSphere(name, 0.5, mass, Vec3(x, 0.0, 0.0));
  ball.linearVelocity = Vec3(vx, 0.0, 0.0);
  ball.friction = 0.0;
  ball.restitution = 1.0;
  return ball;
}

// Scores the velocities along x that the bodies leave with against `expectedX`.
MeterFactory impactMeter(std::vector<double> expectedX) {
  return [expectedX](const SceneSpec& spec, double, double) {
    return std::make_unique<ImpactMeter>(spec.bodies, expectedX);
  };
}

}  // namespace

std::vector<SceneEntry> contactScenes() {
  std::vector<SceneEntry> entries;
  entries.push_back(toLookAt(
      "slope",
      "a unit cube on a static ramp tilted 27.5 degrees, friction 0.5: just past "
      "atan(0.5) = 26.6 degrees, so it slides slowly, a = g (sin a - mu cos a)",
      [] {
        Scene scene = emptyScene(5.0);
        const double angle = 27.5 * (std::numbers::pi / 180.0);
        const Quat tilt = aboutAxis(Vec3::UnitZ(), angle);
        const Vec3 half(5.0, 0.25, 2.0);
        const Vec3 centre(0.0, 2.6, 0.0);
        BodyDef ramp = staticBox("slope", half, centre);
        ramp.orientation = tilt;
        ramp.friction = 0.5;
        // The block sits on the ramp's top face, just touching it, a little up the slope.
        BodyDef block = cube("block", centre + rotate(tilt, Vec3(1.5, half.y() + 0.5, 0.0)));
        block.orientation = tilt;
        block.friction = 0.5;
        scene.bodies = {floorBody(), ramp, block};
        return scene;
      },
      2.0));
  entries.push_back({
      .name = "slope_pair",
      .description = "two unit cubes on ramps of friction 0.5, one at 26 degrees (below the "
                     "friction angle), one at 27.5 degrees (above it)",
      .build =
          [] {
            Scene scene = emptyScene(5.0);
            addSlope(scene, "stick", kStickAngle, Vec3(0.0, 0.0, -3.0));
            addSlope(scene, "slide", kSlideAngle, Vec3(0.0, 0.0, 3.0));
            return scene;
          },
      .quickDuration = 2.0,
      .needs = {},
      .makeMeter = plainMeter<SlopeMeter>(),
      .answer = "mu 0.5: the cube at 26 deg sticks, the one at 27.5 deg slides 1/2 g (sin a - mu "
                "cos a) t^2",
      // The slow slider covers 0.1 m in 2 s; contact softness and the first steps' settling
      // shift it by millimetres, a wrong friction law by centimetres.
      .tolerance = 0.01,
      // 5 cm: a sticking cube that creeps, or a slider off its 0.36 m in 2 s by a seventh.
      .peerTolerance = 0.05,
  });
  entries.push_back({
      .name = "sliding",
      .description = "a unit cube sliding on the floor at 5 m/s, friction 0.5, until it stops",
      .build =
          [] {
            Scene scene = emptyScene(2.0);
            scene.bodies.push_back(floorBody());
            BodyDef block = solidBox("cube", Vec3::Constant(0.5), 1.0, Vec3(0.0, 0.5, 0.0));
            block.linearVelocity = Vec3(kSlideSpeed, 0.0, 0.0);
            scene.bodies.push_back(block);
            return scene;
          },
      .quickDuration = 2.0,
      .needs = {},
      .makeMeter = plainMeter<SlidingMeter>(),
      .answer = "5 m/s, mu 0.5: stops after 2.548 m at 1.019 s",
      // One step at 5 m/s is 8 cm, and the speed falls by mu g dt = 8 cm/s a step: stopping
      // within a step of the exact time leaves the distance within a quarter of a step's travel.
      .tolerance = 0.02,
      // The product rule (mu 0.25) would slide 2.5 m too far.
      .peerTolerance = 0.1,
  });
  entries.push_back(toLookAt(
      "bounce",
      "a sphere dropped with its lowest point 1 m above the floor, restitution "
      "0.8: each bounce peaks at 0.64 of the last",
      [] {
        Scene scene = emptyScene(5.0);
        const double radius = 0.5;
        BodyDef ball = solidSphere("ball", radius, 1.0, Vec3(0.0, 1.0 + radius, 0.0));
        ball.restitution = 0.8;
        scene.bodies = {floorBody(), ball};
        return scene;
      },
      2.0));
  entries.push_back({
      .name = "bounce_pair",
      .description = "two frictionless balls dropped from 1 m onto the floor, restitution 0.5 "
                     "and 0.8",
      .build =
          [] {
            Scene scene = emptyScene(2.5);
            BodyDef ground = floorBody("ground");
            ground.friction = 0.0;
            scene.bodies.push_back(ground);
            for (std::size_t b = 0; b < kRestitutions.size(); ++b) {
              BodyDef ball = solidSphere("ball-" + std::to_string(b), kBallRadius, 1.0,
                                         Vec3(2.0 * static_cast<double>(b) - 1.0,
                                              kDropHeight + kBallRadius, 0.0));
              ball.restitution = kRestitutions[b];
              ball.friction = 0.0;
              scene.bodies.push_back(ball);
            }
            return scene;
          },
      .quickDuration = 2.5,
      .needs = kFrictionless,
      .makeMeter = plainMeter<BounceMeter>(),
      .answer = "dropped from 1 m with e 0.5 and 0.8: rebounds to e^2 and e^4 m",
      // The impact falls between steps of 1/60 s (the ball moves 7 cm in one at 4.4 m/s), which
      // moves each apex by centimetres.
      .tolerance = 0.03,
      // A lost bounce costs its whole height (0.25 to 0.64 m).
      .peerTolerance = 0.1,
  });
  entries.push_back({
      .name = "elastic",
      .description = "two frictionless spheres of 1 and 3 kg meeting head on without gravity, "
                     "restitution 1",
      .build =
          [] {
            Scene scene = emptyScene(2.0);
            scene.settings.gravity = Vec3::Zero();
            scene.bodies.push_back(elasticBall("light", 1.0, -2.0, 2.0));
            scene.bodies.push_back(elasticBall("heavy", 3.0, 1.0, -1.0));
            return scene;
          },
      .quickDuration = 2.0,
      .needs = kFrictionless,
      // 1D elastic impact: v1' = ((m1 - m2) v1 + 2 m2 v2) / (m1 + m2), and symmetrically.
      .makeMeter = impactMeter({-2.5, 0.5}),
      .answer = "1 kg at 2 m/s meets 3 kg at -1 m/s, e = 1: they leave at -2.5 and 0.5 m/s",
      .tolerance = kExactImpactTolerance,
      // A twentieth of the 2 m/s approach: soft contacts may give back a little less.
      .peerTolerance = 0.1,
  });
  entries.push_back({
      .name = "cradle",
      .description = "Newton's cradle without strings: 5 equal touching spheres, restitution 1, "
                     "no gravity; the first hits the row at 2 m/s",
      .build =
          [] {
            Scene scene = emptyScene(10.0);
            scene.settings.gravity = Vec3::Zero();
            const double radius = 0.5;
            for (int i = 0; i < 5; ++i) {
              BodyDef ball = solidSphere("ball-" + std::to_string(i + 1), radius, 1.0,
                                         Vec3(2.0 * radius * i, 0.0, 0.0));
              ball.friction = 0.0;
              ball.restitution = 1.0;
              scene.bodies.push_back(ball);
            }
            // The first ball starts touching its neighbour and moving into it: the impact is
            // immediate. 2 m/s is above the 1 m/s restitution threshold, below which contacts
            // do not bounce.
            scene.bodies[0].linearVelocity = Vec3(2.0, 0.0, 0.0);
            return scene;
          },
      .quickDuration = 2.0,
      .needs = kFrictionless,
      .makeMeter = impactMeter({0.0, 0.0, 0.0, 0.0, 2.0}),
      .answer = "5 touching equal spheres, e = 1, the first moving at 2 m/s: only the last "
                "leaves, at 2 m/s",
      .tolerance = kExactImpactTolerance,
      // A twentieth of the 2 m/s: the row passes the impulse on instead of sharing it out.
      .peerTolerance = 0.1,
  });
  entries.push_back({
      .name = "cradle_gap",
      .description = "Newton's cradle without strings: the first of 5 equal spheres, restitution "
                     "1, no gravity, crosses a 0.5 m gap at 2 m/s to hit the other four",
      .build =
          [] {
            Scene scene = emptyScene(2.0);
            scene.settings.gravity = Vec3::Zero();
            scene.bodies.push_back(elasticBall("ball-1", 1.0, -1.5, 2.0));
            for (int i = 1; i < 5; ++i)
              scene.bodies.push_back(
                  elasticBall("ball-" + std::to_string(i + 1), 1.0, i - 1.0, 0.0));
            return scene;
          },
      .quickDuration = 2.0,
      .needs = kFrictionless,
      .makeMeter = impactMeter({0.0, 0.0, 0.0, 0.0, 2.0}),
      .answer = "5 equal spheres, e = 1, the first hits the row at 2 m/s: only the last leaves, "
                "at 2 m/s",
      .tolerance = kExactImpactTolerance,
      // A twentieth of the 2 m/s: the row passes the impulse on instead of sharing it out.
      .peerTolerance = 0.1,
  });
  return entries;
}

}  // namespace tumble::catalog
