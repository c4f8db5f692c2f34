// Bodies at rest on each other: the known answer is that nothing moves.

#include <algorithm>
#include <cmath>

#include "meter_tools.h"
#include "scene_builders.h"
#include "scene_families.h"

namespace tumble::catalog {
namespace {

// A cube that ends further than this from where it started has fallen off the stack.
constexpr double kCollapseDistance = 0.5;  // m, half a cube

// Drift of resting boxes: how far any of them ever got from its start.
class StackMeter : public Meter {
public:
  void observe(double, const std::vector<BodyState>& states) override {
    if (start_.empty()) {
      for (const BodyState& s : states) start_.push_back(s.position);
      final_.assign(states.size(), 0.0);
    }
    for (std::size_t i = 0; i < states.size(); ++i) {
      const double drift = (states[i].position - start_[i]).norm();
      maxDrift_ = std::max(maxDrift_, drift);
      maxTilt_ = std::max(maxTilt_, tiltFromUp(states[i].orientation));
      final_[i] = drift;
    }
    top_ = states.back().position.y() - start_.back().y();
  }
  Measurement result() const override {
    double sum = 0.0;
    int collapsed = 0;
    for (double d : final_) {
      sum += d;
      if (d > kCollapseDistance) ++collapsed;
    }
    const double moving = static_cast<double>(std::max<std::size_t>(final_.size(), 1));
    return {"drift",
            "m",
            maxDrift_,
            {{"mean_final_drift_m", sum / moving},
             {"top_height_change_m", top_},
             {"max_tilt_rad", maxTilt_},
             {"collapsed", static_cast<double>(collapsed)}}};
  }

private:
  std::vector<Vec3> start_;
  std::vector<double> final_;
  double maxDrift_ = 0.0, maxTilt_ = 0.0, top_ = 0.0;
};

// The static ground's state is reported too; the stack meters skip it by looking at the bodies
// after it.
class SkipFirst : public Meter {
public:
  explicit SkipFirst(std::unique_ptr<Meter> inner) : inner_(std::move(inner)) {}
  void observe(double time, const std::vector<BodyState>& states) override {
    moving_.assign(states.begin() + 1, states.end());
    inner_->observe(time, moving_);
  }
  Measurement result() const override { return inner_->result(); }

private:
  std::unique_ptr<Meter> inner_;
  std::vector<BodyState> moving_;
};

std::unique_ptr<Meter> stackMeter(const SceneSpec&, double, double) {
  return std::make_unique<SkipFirst>(std::make_unique<StackMeter>());
}

// A pyramid of unit cubes `base` along its bottom row, resting on the floor.
void addPyramid(Scene& scene, int base) {
  for (int row = 0; row < base; ++row) {
    const int count = base - row;
    for (int i = 0; i < count; ++i) {
      const double x = (i - (count - 1) / 2.0) * 1.0;
      scene.bodies.push_back(
          cube("cube-" + std::to_string(row) + "-" + std::to_string(i), Vec3(x, 0.5 + row, 0.0)));
    }
  }
}

// A resting stack's cubes start exactly touching, so any motion is the solver's: a few
// millimetres is the soft contacts settling (linear slop 5 mm), a centimetre would be a stack
// visibly creeping.
constexpr double kStackDriftTolerance = 0.01;  // m

// A stack of cubes on the floor at rest, scored by how far any cube drifts.
SceneEntry restingStack(std::string name, std::string description, std::function<Scene()> build,
                        double quickDuration, std::string answer) {
  SceneEntry entry =
      toLookAt(std::move(name), std::move(description), std::move(build), quickDuration);
  entry.makeMeter = stackMeter;
  entry.answer = std::move(answer);
  entry.tolerance = kStackDriftTolerance;
  entry.peerTolerance = 0.05;  // a twentieth of a cube: the stack stands
  return entry;
}

// The heavy cube's sinking into the light one and the light one's into the floor.
class MassRatioMeter : public Meter {
public:
  void observe(double, const std::vector<BodyState>& states) override {
    const double light = states[1].position.y(), heavy = states[2].position.y();
    if (!started_) {
      light0_ = light;
      heavy0_ = heavy;
      started_ = true;
    }
    heavySink_ = std::max(heavySink_, heavy0_ - heavy);
    lightSink_ = std::max(lightSink_, light0_ - light);
    gap_ = heavy - light;
    slide_ = std::max(slide_, std::abs(states[2].position.x() - states[1].position.x()));
  }
  Measurement result() const override {
    return {"sinking",
            "m",
            heavySink_,
            {{"light_sinking_m", lightSink_},
             {"final_centre_gap_m", gap_},
             {"max_offset_x_m", slide_}}};
  }

private:
  bool started_ = false;
  double light0_ = 0.0, heavy0_ = 0.0, heavySink_ = 0.0, lightSink_ = 0.0, gap_ = 1.0, slide_ = 0.0;
};

class ConeRestMeter : public Meter {
public:
  void observe(double, const std::vector<BodyState>& states) override {
    const BodyState& cone = states[1];
    if (!started_) {
      start_ = cone.position;
      started_ = true;
    }
    tilt_ = std::max(tilt_, tiltFromUp(cone.orientation));
    drop_ = std::max(drop_, start_.y() - cone.position.y());
    Vec3 horizontal = cone.position - start_;
    horizontal.y() = 0.0;
    slide_ = std::max(slide_, horizontal.norm());
  }
  Measurement result() const override {
    return {"tilt", "rad", tilt_, {{"max_centre_drop_m", drop_}, {"max_slide_m", slide_}}};
  }

private:
  bool started_ = false;
  Vec3 start_ = Vec3::Zero();
  double tilt_ = 0.0, drop_ = 0.0, slide_ = 0.0;
};

}  // namespace

std::vector<SceneEntry> stackingScenes() {
  std::vector<SceneEntry> entries;
  entries.push_back(restingStack(
      "tower", "10 unit cubes stacked on the floor, each exactly touching the next",
      [] {
        Scene scene = emptyScene(10.0);
        scene.bodies.push_back(floorBody());
        for (int i = 0; i < 10; ++i)
          scene.bodies.push_back(cube("cube-" + std::to_string(i), Vec3(0.0, 0.5 + i, 0.0)));
        return scene;
      },
      2.0, "10 touching unit cubes at rest: no cube moves"));
  entries.push_back(restingStack(
      "pyramid", "a pyramid of 55 unit cubes, 10 along its base, resting on the floor",
      [] {
        Scene scene = emptyScene(10.0);
        scene.bodies.push_back(floorBody());
        addPyramid(scene, 10);
        return scene;
      },
      1.0, "55 touching unit cubes, base 10, at rest: no cube moves"));
  entries.push_back(restingStack(
      "pyramid20", "a pyramid of 210 unit cubes, 20 along its base, resting on the floor",
      [] {
        Scene scene = emptyScene(5.0);
        scene.bodies.push_back(floorBody());
        addPyramid(scene, 20);
        return scene;
      },
      1.0, "210 touching unit cubes, base 20, at rest: no cube moves"));
  entries.push_back({
      .name = "mass_ratio",
      .description = "a 100 kg unit cube resting on a 1 kg unit cube on the floor",
      .build =
          [] {
            Scene scene = emptyScene(5.0);
            scene.bodies.push_back(floorBody());
            BodyDef light = cube("light", Vec3(0.0, 0.5, 0.0));
            light.mass = 1.0;
            BodyDef heavy = cube("heavy", Vec3(0.0, 1.5, 0.0));
            heavy.mass = 100.0;
            scene.bodies.push_back(light);
            scene.bodies.push_back(heavy);
            return scene;
          },
      .quickDuration = 1.0,
      .needs = {},
      .makeMeter = plainMeter<MassRatioMeter>(),
      .answer = "a 100 kg cube on a 1 kg cube at rest: the heavy one does not sink",
      // The heavy cube presses the light one 100 times harder than its own weight: sinking by
      // the linear slop (5 mm) and a little more is the contact's softness, not a failure.
      .tolerance = 0.01,
      // Five centimetres of sinking: the light cube is visibly crushed.
      .peerTolerance = 0.05,
  });
  entries.push_back({
      .name = "cone_rest",
      .description = "a cone r 0.5 m, h 1 m standing on its base on the floor",
      .build =
          [] {
            Scene scene = emptyScene(10.0);
            scene.bodies.push_back(floorBody());
            // Centre of mass a quarter of the height above the base, which touches the floor.
            scene.bodies.push_back(solidCone("cone", 0.5, 1.0, 1.0, Vec3(0.0, 0.25, 0.0)));
            return scene;
          },
      .quickDuration = 1.0,
      .needs = {},
      .makeMeter = plainMeter<ConeRestMeter>(),
      .answer = "a cone r 0.5 m, h 1 m standing on its base: it stays upright",
      // Standing on its base it has nothing to tip it over: a hundredth of a radian is already
      // more rocking than its flat contact should allow.
      .tolerance = 0.01,
      // About 3 degrees of rocking on a flat base.
      .peerTolerance = 0.05,
  });
  return entries;
}

}  // namespace tumble::catalog
