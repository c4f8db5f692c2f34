#pragma once
// Where the catalogue's scene files live, and how a name on the command line becomes one.
// demos/scenes/NAME.json is the catalogue entry NAME written out by `tumble export-scenes`.

#include <filesystem>
#include <string>

namespace tumble::demos {

/// $TUMBLE_SCENES_DIR when set, otherwise demos/scenes in the source tree this was built from.
std::filesystem::path scenesDirectory();

/// A path for anything ending in ".json" or containing a '/', otherwise the file of the catalogue
/// scene of that name. Throws tumble::Error when the catalogue has no such scene, or its file is
/// missing.
std::filesystem::path resolveScene(const std::string& nameOrPath);

}  // namespace tumble::demos
