// The intermediate-axis box: torque-free, so energy and the world angular momentum vector are
// constants, and its orientation is compared with a reference integrated far more finely.

#include <algorithm>
#include <cmath>

#include "free_rotation_reference.h"
#include "meter_tools.h"
#include "scene_builders.h"
#include "scene_families.h"

namespace tumble::catalog {
namespace {

// RK4's error falls as h^4: at h <= 1e-4 s it is below 1e-12 over these runs, far under any
// engine's at the steps benchmarked.
constexpr double kReferenceStep = 1e-4;

// The long axis (body y) flips against world y, along which L points: the crossings of the
// plane normal to y, spaced half a flip period apart.
template <typename OrientationAt>
double halfFlipPeriod(std::size_t samples, double dt, OrientationAt orientationAt) {
  return meanInterval(
      flipTimes(samples, dt, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), orientationAt));
}

class DzhanibekovMeter : public Meter {
public:
  DzhanibekovMeter(BodySpec body, double dt, double duration) : body_(std::move(body)), dt_(dt) {
    RotationState start;
    start.orientation = body_.orientation;
    start.bodyOmega = body_.orientation.conjugate() * body_.angularVelocity;
    const double h = dt / std::ceil(dt / kReferenceStep);
    reference_ = referenceTrajectory(start, body_.principalInertia, duration, dt, h);
  }

  void observe(double time, const std::vector<BodyState>& states) override {
    const BodyState& s = states[0];
    const double energy = kineticEnergy({body_}, states);
    const Eigen::Vector3d momentum = spinMomentum(body_, s);
    if (orientations_.empty()) {
      e0_ = energy;
      l0_ = momentum;
    }
    orientations_.push_back(s.orientation);
    energyDrift_ = std::max(energyDrift_, std::abs(energy - e0_) / e0_);
    momentumDrift_ = std::max(momentumDrift_, (momentum - l0_).norm() / l0_.norm());
    normDrift_ = std::max(normDrift_, std::abs(momentum.norm() - l0_.norm()) / l0_.norm());
    const auto index = static_cast<std::size_t>(std::lround(time / dt_));
    if (index < reference_.size())
      orientationError_ = std::max(orientationError_,
                                   rotationBetween(s.orientation, reference_[index].orientation));
  }

  Measurement result() const override {
    const std::size_t samples = std::min(orientations_.size(), reference_.size());
    const double period =
        halfFlipPeriod(samples, dt_, [&](std::size_t i) { return orientations_[i]; });
    const double referencePeriod =
        halfFlipPeriod(samples, dt_, [&](std::size_t i) { return reference_[i].orientation; });
    const double periodError =
        referencePeriod > 0.0 ? std::abs(period - referencePeriod) / referencePeriod : 0.0;
    return {"orientation_error",
            "rad",
            orientationError_,
            {{"energy_drift_rel", energyDrift_},
             {"L_vector_drift_rel", momentumDrift_},
             {"L_norm_drift_rel", normDrift_},
             {"half_flip_period_s", period},
             {"reference_half_flip_period_s", referencePeriod},
             {"flip_period_error_rel", periodError}}};
  }

private:
  BodySpec body_;
  double dt_;
  std::vector<RotationState> reference_;
  std::vector<Eigen::Quaterniond> orientations_;
  Eigen::Vector3d l0_ = Eigen::Vector3d::UnitY();
  double e0_ = 1.0, energyDrift_ = 0.0, momentumDrift_ = 0.0, normDrift_ = 0.0,
         orientationError_ = 0.0;
};

}  // namespace

std::vector<SceneEntry> rotationScenes() {
  std::vector<SceneEntry> entries;
  entries.push_back({
      .name = "dzhanibekov",
      .description = "a 1 x 2 x 3 m box spun about its intermediate axis flips every few seconds",
      .build =
          [] {
            Scene scene = emptyScene(60.0);
            scene.settings.gravity = Vec3::Zero();
            BodyDef box;
            box.name = "box";
            box.shape.emplace<collision::Box>(Vec3(0.5, 1.0, 1.5));
            box.mass = 1.0;
            box.angularVelocity = Vec3(0.01, 5.0, 0.01);  // nearly about the intermediate axis
            scene.bodies.push_back(box);
            return scene;
          },
      .quickDuration = 5.0,
      .needs = {.contacts = false, .friction = false, .gyroscopic = true, .speculative = false},
      .makeMeter =
          [](const SceneSpec& spec, double dt, double duration) {
            return std::make_unique<DzhanibekovMeter>(spec.bodies.at(0), dt, duration);
          },
      .answer = "box 1x2x3 m spun at (0.01, 5, 0.01) rad/s: E and L constant, orientation as RK4 "
                "at 1e-4 s",
      // Tumble's default integrator keeps this spin on the RK4 reference to rounding over the
      // quick run (3e-13 rad measured): a micro-radian leaves other compilers' and platforms'
      // rounding a factor of a million, and is still far below an error one could see.
      .tolerance = 1e-6,
      // A tenth of a radian after 5 s: the flip comes when it should.
      .peerTolerance = 0.1,
  });
  return entries;
}

}  // namespace tumble::catalog
