#pragma once
// The built-in scenes, as the tests reach them: the catalogue's names, and each one's file in
// demos/scenes (the catalogue written out, held to it by
// SceneCatalog.FilesAreTheCatalogueExported).

#include <filesystem>
#include <string>
#include <vector>

#include "scene_catalog.h"
#include "tumble/scene.h"

namespace tumble::testing {

/// Every catalogue scene's name, in the catalogue's order.
inline std::vector<std::string> builtinSceneNames() {
  std::vector<std::string> names;
  for (const catalog::SceneEntry& entry : catalog::scenes()) names.push_back(entry.name);
  return names;
}

inline std::filesystem::path builtinSceneFile(const std::string& name) {
  return std::filesystem::path(TUMBLE_SCENES_DIR) / (name + ".json");
}

inline Scene loadBuiltinScene(const std::string& name) { return loadScene(builtinSceneFile(name)); }

}  // namespace tumble::testing
