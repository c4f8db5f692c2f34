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

std::unique_ptr<World> buildSceneWorld(const Scene& scene, const std::string& source) {
  std::unique_ptr<World> world;
  try {
    world = std::make_unique<World>(scene.settings);
  } catch (const SceneError&) {
    throw;
  } catch (const Error& e) {
    throw SceneError(source, "world", e.what());
  }
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const BodyDef& def = scene.bodies[i];
    try {
      world->createBody(def);
    } catch (const Error& e) {
      std::string reason = e.what();
      // A name that was itself refused is already in the message, quoted with escapes.
      if (!def.name.empty() && collision::detail::textProblem(def.name, kMaxSceneNameBytes).empty()) {
        reason += " (body '" + def.name + "')";
      }
      throw SceneError(source, "bodies[" + std::to_string(i) + "]", reason);
    }
  }
  return world;
}

}  // namespace detail

std::unique_ptr<World> buildWorld(const Scene& scene) {
  // The name heads every message below, so it must be fit to print first.
  if (const std::string problem = collision::detail::textProblem(scene.name, kMaxSceneNameBytes);
      !problem.empty()) {
    throw SceneError("scene", "name", problem + ", got " + collision::detail::quotedForMessage(scene.name));
  }
  return detail::buildSceneWorld(scene, scene.name.empty() ? "scene" : "scene '" + scene.name + "'");
}

}  // namespace tumble
