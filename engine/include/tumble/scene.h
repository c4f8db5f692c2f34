#pragma once
// Scene files: a world's settings and bodies as JSON (format "tumble-scene/1", docs/scenes.md).
//
// Loading is two-phase so that a bad file never leaves a half-built world behind: `parseScene`
// reads and checks everything into a plain `Scene`, and `buildWorld` turns a Scene into a World
// only when every body in it was accepted.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tumble/body.h"
#include "tumble/error.h"
#include "tumble/world.h"
#include "tumble/world_settings.h"

namespace tumble {

/// The value of a scene file's "format" key; the only one this version reads.
inline constexpr std::string_view kSceneFormat = "tumble-scene/1";

// Limits of the format, so that no file, however made, can make reading it take unbounded time or
// memory (docs/scenes.md#limits). Reading is linear in the file's size.

/// The largest scene file (or text given to parseScene), in bytes: 16 MiB holds the most bodies
/// with every key given, full-precision numbers and the longest names, as `toJson` writes them.
inline constexpr std::size_t kMaxSceneBytes = std::size_t{16} << 20;
/// The most bodies a scene file may hold. Loading builds a world, and the broadphase takes each
/// new body in time that grows with the bodies it overlaps: 10,000 bodies piled on one spot load
/// in about two seconds, ten times as many would take minutes.
inline constexpr std::size_t kMaxSceneBodies = 10'000;
/// The deepest a scene file may nest arrays and objects; the format itself needs 6.
inline constexpr std::size_t kMaxSceneDepth = 32;
/// The longest name, a scene's or a body's, in bytes of UTF-8; Body::fromDef refuses a longer
/// body name too.
inline constexpr std::size_t kMaxSceneNameBytes = 256;
/// The longest `description`, in bytes of UTF-8.
inline constexpr std::size_t kMaxSceneDescriptionBytes = 1024;

/// A bad scene: the message reads "SOURCE: PATH: REASON", e.g.
/// "tower.json: bodies[3].shape.box.half_extents[1] = -1: a size must be greater than zero".
class SceneError : public Error {
public:
  /// what() becomes "source: path: reason", or "source: reason" for an empty path.
  SceneError(std::string source, std::string path, std::string reason);

  const std::string& source() const { return source_; }  ///< file name, or the scene's label
  const std::string& path() const { return path_; }      ///< JSON path; empty for the whole file
  const std::string& reason() const { return reason_; }  ///< what is wrong with the value

private:
  std::string source_;
  std::string path_;
  std::string reason_;
};

/// Everything a scene file says, checked but not yet turned into a world.
struct Scene {
  std::string name;             ///< the label in buildWorld's messages ("scene 'x'"); may be empty
  std::string description;      ///< a line for listings; written back by toJson, otherwise unused
  WorldSettings settings;       ///< the world's; keys the file leaves out keep their defaults
  double dt = 1.0 / 60.0;       ///< s, the fixed step a run uses
  double duration = 10.0;       ///< s of simulated time a run lasts unless told otherwise
  std::vector<BodyDef> bodies;  ///< created by buildWorld in this order
};

/// Parses and checks a scene; `sourceName` (usually the file name) heads every error message.
/// Throws SceneError for malformed JSON, a missing, unknown or mistyped key, a bad value, or a
/// body that World would reject.
Scene parseScene(std::string_view json, std::string_view sourceName);

/// Reads `file` and parses it; a file that cannot be read is a SceneError too.
Scene loadScene(const std::filesystem::path& file);

/// A fresh world with the scene's settings and every body, in order. Throws SceneError naming
/// the body (`bodies[4]: ...`) if any is rejected; no world is returned then.
std::unique_ptr<World> buildWorld(const Scene& scene);

/// The scene as JSON that `parseScene` reads back to an equal Scene. Throws tumble::Error for
/// what the format cannot express: `BodyDef::massProperties`, or a thin shell that is not a
/// sphere. The thread count is not saved (kWorldSettingsFields marks it Stored::Never).
std::string toJson(const Scene& scene);

/// Writes `toJson(scene)` to `file`; throws tumble::Error if it cannot.
void saveScene(const Scene& scene, const std::filesystem::path& file);

// The names the scene format and the command line use for enumerated settings ("symplectic2",
// "soft_step") are `nameOf` and `enumFromName` in tumble/enum_names.h.

}  // namespace tumble
