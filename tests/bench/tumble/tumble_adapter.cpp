// Tumble behind the benchmark's adapter interface.

#include <stdexcept>

#include "engine_adapter.h"
#include "tumble/world.h"
#include "tumble_presets.h"

namespace bench {
namespace {

// Emplaced in place: assigning a whole variant trips a false -Wmaybe-uninitialized in g++ 12.
void setShape(tumble::collision::Shape& shape, const BodySpec& body) {
  switch (body.shape) {
    case ShapeKind::Sphere: shape.emplace<tumble::collision::Sphere>(body.radius); return;
    case ShapeKind::Box: shape.emplace<tumble::collision::Box>(body.halfExtents); return;
    case ShapeKind::Cone: shape.emplace<tumble::collision::Cone>(body.radius, body.height); return;
  }
  throw std::invalid_argument("tumble: unknown shape");
}

class TumbleAdapter : public EngineAdapter {
public:
  std::string engine() const override { return "tumble"; }
  std::string version() const override { return TUMBLE_BENCH_TUMBLE_VERSION; }
  std::vector<Preset> presets(const SceneSpec& scene) const override {
    return tumblePresets(scene);
  }
  std::string substitutions(const SceneSpec&) const override { return ""; }

  void build(const SceneSpec& scene, const std::string& preset, double dt) override {
    tumble::WorldSettings settings = tumbleSettings(preset);
    settings.gravity = scene.gravity;
    world_ = std::make_unique<tumble::World>(settings);
    ids_.clear();
    dt_ = dt;
    stageSums_ = {};
    profiledSteps_ = 0;
    for (const BodySpec& spec : scene.bodies) {
      tumble::BodyDef def;
      def.name = spec.name;
      setShape(def.shape, spec);
      // Tumble puts the collider at the shape's centroid offset by itself; the spec must agree.
      const tumble::Vec3 offset = -tumble::collision::centroid(def.shape);
      if ((offset - spec.shapeOffset).norm() > 1e-12)
        throw std::invalid_argument("tumble: shape offset of '" + spec.name +
                                    "' is not its centroid's");
      if (spec.mass > 0.0) {
        def.massProperties = tumble::MassProperties{spec.mass, spec.principalInertia};
      } else {
        def.type = tumble::BodyType::Static;
      }
      def.position = spec.position;
      def.orientation = spec.orientation;
      def.linearVelocity = spec.linearVelocity;
      def.angularVelocity = spec.angularVelocity;
      def.friction = presetAddsFriction(preset) ? 0.5 : spec.friction;
      def.restitution = spec.restitution;
      ids_.push_back(world_->createBody(def));
    }
  }

  void step() override {
    world_->step(dt_);
    const tumble::StepProfile& last = world_->profile();
    for (const auto& stage : tumble::StepProfile::kStages) stageSums_.*stage.ms += last.*stage.ms;
    ++profiledSteps_;
  }

  std::vector<std::string> stageNames() const override {
    std::vector<std::string> names;
    for (const auto& stage : tumble::StepProfile::kStages) names.emplace_back(stage.name);
    return names;
  }

  std::vector<double> takeStageMilliseconds() override {
    std::vector<double> means;
    for (const auto& stage : tumble::StepProfile::kStages)
      means.push_back(profiledSteps_ > 0 ? stageSums_.*stage.ms / profiledSteps_ : 0.0);
    stageSums_ = {};
    profiledSteps_ = 0;
    return means;
  }

  void readStates(std::vector<BodyState>& out) const override {
    out.resize(ids_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      const tumble::Body& body = world_->body(ids_[i]);
      out[i].position = body.position();
      out[i].orientation = body.orientation();
      out[i].linearVelocity = body.linearVelocity();
      out[i].angularVelocity = body.angularVelocity();
    }
  }

private:
  std::unique_ptr<tumble::World> world_;
  std::vector<tumble::BodyId> ids_;
  double dt_ = 1.0 / 60.0;
  tumble::StepProfile stageSums_;  // ms per stage, summed over the steps since the last take
  long profiledSteps_ = 0;
};

}  // namespace

std::unique_ptr<EngineAdapter> makeTumbleAdapter() { return std::make_unique<TumbleAdapter>(); }

}  // namespace bench
