// Scene -> World, all or nothing: the world is a local until the last body is in, so a rejected
// body leaves nothing half-built behind.

#include <string>
#include <utility>

#include "scene_build.h"
#include "tumble/internal/validation.h"

namespace tumble {

SceneError::SceneError(std::string source, std::string path, std::string reason)
    : Error(source + ": " + (path.empty() ? std::string() : path + ": ") + reason),
      source_(std::move(source)),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

namespace detail {

namespace {

// A body's error, headed by its index and followed by its name when that is fit to print (a name
// that was itself refused is already in the message, quoted with escapes).
SceneError bodyError(const std::string& source, std::size_t index, const BodyDef& def,
                     const Error& e) {
  std::string reason = e.what();
  if (!def.name.empty() && collision::detail::textProblem(def.name, kMaxSceneNameBytes).empty()) {
    reason += " (body '" + def.name + "')";
  }
  return SceneError(source, "bodies[" + std::to_string(index) + "]", reason);
}

}  // namespace

void checkScene(const Scene& scene, const std::string& source) {
  try {
    validate(scene.settings);
  } catch (const Error& e) {
    throw SceneError(source, "world", e.what());
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    try {
      validate(scene.bodies[i]);
    } catch (const Error& e) {
      throw bodyError(source, i, scene.bodies[i], e);
    }
  }
}

std::unique_ptr<World> buildSceneWorld(const Scene& scene, const std::string& source) {
  checkScene(scene, source);
  auto world = std::make_unique<World>(scene.settings);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    try {
      world->createBody(scene.bodies[i]);
    } catch (const Error& e) {
      throw bodyError(source, i, scene.bodies[i], e);  // what no single body shows (ids run out)
    }
  }
  return world;
}

}  // namespace detail

std::unique_ptr<World> buildWorld(const Scene& scene) {
  // The name heads every message below, so it must be fit to print first.
  if (const std::string problem = collision::detail::textProblem(scene.name, kMaxSceneNameBytes);
      !problem.empty()) {
    throw SceneError("scene", "name",
                     problem + ", got " + collision::detail::quotedForMessage(scene.name));
  }
  return detail::buildSceneWorld(scene,
                                 scene.name.empty() ? "scene" : "scene '" + scene.name + "'");
}

}  // namespace tumble
