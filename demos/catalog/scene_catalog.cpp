#include "scene_catalog.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "scene_families.h"
#include "tumble/mass_properties.h"

namespace tumble::catalog {
namespace {

std::vector<SceneEntry> gather() {
  std::vector<SceneEntry> all;
  // The families, in the order `tumble list` shows them.
  for (auto family : {showcaseScenes, stackingScenes, contactScenes, rotationScenes, pileScenes}) {
    for (SceneEntry& entry : family()) all.push_back(std::move(entry));
  }
  std::set<std::string> names;
  for (SceneEntry& entry : all) {
    if (!names.insert(entry.name).second)
      throw Error("scene catalogue: two entries are named " + entry.name);
    // The entry says its name and description once; the scene it builds carries them.
    entry.build = [build = std::move(entry.build), name = entry.name,
                   description = entry.description] {
      Scene scene = build();
      scene.name = name;
      scene.description = description;
      return scene;
    };
  }
  return all;
}

ShapeKind shapeKind(const collision::Shape& shape) {
  if (std::holds_alternative<collision::Sphere>(shape)) return ShapeKind::Sphere;
  if (std::holds_alternative<collision::Cone>(shape)) return ShapeKind::Cone;
  return ShapeKind::Box;
}

MassProperties massOf(const BodyDef& def) {
  if (def.massProperties) return *def.massProperties;
  if (def.density) return massPropertiesFromDensity(def.shape, def.massDistribution, *def.density);
  return massPropertiesOf(def.shape, def.massDistribution, def.mass.value_or(1.0));
}

}  // namespace

const std::vector<SceneEntry>& scenes() {
  static const std::vector<SceneEntry> all = gather();
  return all;
}

const SceneEntry* findScene(const std::string& name) {
  for (const SceneEntry& entry : scenes())
    if (entry.name == name) return &entry;
  return nullptr;
}

bool engineNeutral(const Scene& scene, std::string* why) {
  auto refuse = [why](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  const WorldSettings defaults;
  if (scene.settings.angularIntegrator != defaults.angularIntegrator ||
      scene.settings.rotationUpdate != defaults.rotationUpdate ||
      scene.settings.dampingModel != defaults.dampingModel)
    return refuse("it picks Tumble's own integrator, rotation update or damping model");
  for (const BodyDef& def : scene.bodies) {
    if (def.type == BodyType::Kinematic) return refuse(def.name + " is kinematic");
    if (def.linearDamping != 0.0 || def.angularDamping != 0.0)
      return refuse(def.name + " is damped");
    if (def.gravityScale != 1.0) return refuse(def.name + " scales its gravity");
    if (def.rollingResistance != 0.0 || def.spinningFriction != 0.0)
      return refuse(def.name + " has rolling resistance or spinning friction");
    if (def.collisionGroup != BodyDef{}.collisionGroup ||
        def.collisionMask != BodyDef{}.collisionMask)
      return refuse(def.name + " filters its collisions");
  }
  return true;
}

SceneSpec toSpec(const Scene& scene, const SceneNeeds& needs) {
  std::string why;
  if (!engineNeutral(scene, &why))
    throw Error("scene " + scene.name + ": peers cannot run it: " + why);
  SceneSpec spec;
  spec.name = scene.name;
  spec.gravity = scene.settings.gravity;
  spec.duration = scene.duration;
  spec.needs = needs;
  for (const BodyDef& def : scene.bodies) {
    BodySpec body;
    body.name = def.name;
    body.shape = shapeKind(def.shape);
    if (const auto* sphere = std::get_if<collision::Sphere>(&def.shape))
      body.radius = sphere->radius;
    if (const auto* box = std::get_if<collision::Box>(&def.shape))
      body.halfExtents = box->halfExtents;
    if (const auto* cone = std::get_if<collision::Cone>(&def.shape)) {
      body.radius = cone->radius;
      body.height = cone->height;
      body.shapeOffset = -collision::centroid(def.shape);
    }
    if (def.type == BodyType::Static) {
      body.mass = 0.0;
      body.principalInertia = Vec3::Zero();
    } else {
      const MassProperties mass = massOf(def);
      body.mass = mass.mass;
      body.principalInertia = mass.principalInertia;
    }
    body.position = def.position;
    body.orientation = def.orientation;
    body.linearVelocity = def.linearVelocity;
    body.angularVelocity = def.angularVelocity;
    body.friction = def.friction;
    body.restitution = def.restitution;
    spec.bodies.push_back(body);
  }
  return spec;
}

std::vector<std::string> exportScenes(const std::string& directory) {
  std::filesystem::create_directories(directory);
  std::vector<std::string> written;
  for (const SceneEntry& entry : scenes()) {
    const std::filesystem::path file = std::filesystem::path(directory) / (entry.name + ".json");
    saveScene(entry.build(), file);
    written.push_back(file.string());
  }
  return written;
}

}  // namespace tumble::catalog
