#pragma once
// Shared by the scene reader and buildWorld: a Scene checked, or built into a world, with errors
// headed by `source`.

#include <memory>
#include <string>

#include "tumble/scene.h"

namespace tumble::detail {

/// Throws SceneError for the first setting or body a World would refuse, without building one:
/// "world" for a setting, "bodies[i]" (and the body's name) for a body.
void checkScene(const Scene& scene, const std::string& source);

/// The scene's world, all or nothing; errors as checkScene words them.
std::unique_ptr<World> buildSceneWorld(const Scene& scene, const std::string& source);

}  // namespace tumble::detail
