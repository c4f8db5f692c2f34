#include "scene_files.h"

#include <cstdlib>

#include "scene_catalog.h"
#include "tumble/error.h"

namespace tumble::demos {

std::filesystem::path scenesDirectory() {
  if (const char* dir = std::getenv("TUMBLE_SCENES_DIR"); dir && *dir) return dir;
  return TUMBLE_SCENES_DIR;  // compiled in by demos/CMakeLists.txt
}

std::filesystem::path resolveScene(const std::string& nameOrPath) {
  const std::filesystem::path asPath(nameOrPath);
  if (asPath.extension() == ".json" || nameOrPath.find('/') != std::string::npos) return asPath;
  if (!catalog::findScene(nameOrPath)) {
    throw Error("scene = " + nameOrPath +
                ": no built-in scene of that name (tumble list shows them; or give a .json file)");
  }
  const std::filesystem::path file = scenesDirectory() / (nameOrPath + ".json");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw Error("scene = " + nameOrPath + ": " + file.string() +
                " is missing (tumble export-scenes " + scenesDirectory().string() + " writes it)");
  }
  return file;
}

}  // namespace tumble::demos
